// The operator's allocation of uav_ids to identities (service.uav_id_owners): who may
// register which uav_ids. Empty: anyone may register any uav_id (first come, first served).
// Otherwise every uav_id belongs to at most one identity, and a registration of a uav_id by
// any other identity, or of a uav_id allocated to none, is refused REASON_NOT_ALLOCATED.
//
// The identity of a registering participant is the name it announces in discovery
// (DomainParticipantQos::name; skylink-agent --identity). Without DDS Security any
// participant can announce any name: the allocation then keeps careless participants apart (a
// second fleet on overlapping ids, a misconfigured launcher), not hostile ones
// (docs/dds.md, "Threat model").
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "skylink/common/field_error.hpp"
#include "skylink/dds/uav_id_filter.hpp"

namespace skylink::netsvc {

// One identity's share, as the YAML gives it: `identity: "1-5000,7000"`.
struct UavIdAllocation {
  std::string identity;
  std::string uav_ids;
  friend bool operator==(const UavIdAllocation&, const UavIdAllocation&) = default;
};

// Longest identity accepted: a DDS participant name (string_255).
inline constexpr std::size_t kMaxIdentityLength = 255;

// Errors name service.uav_id_owners.<identity>: an empty or too long identity, ranges that do
// not parse, and a uav_id allocated to two identities.
FieldErrors validate_uav_id_owners(const std::vector<UavIdAllocation>& allocations);

class UavIdOwners {
 public:
  UavIdOwners() = default;
  // The allocations must be valid (validate_uav_id_owners); throws std::invalid_argument if not.
  explicit UavIdOwners(const std::vector<UavIdAllocation>& allocations);

  bool empty() const { return entries_.empty(); }
  // The identity the uav_id is allocated to; nullopt if none.
  std::optional<std::string> owner_of(std::uint32_t uav_id) const;

 private:
  struct Entry {
    dds::UavIdRange range;
    std::string identity;
  };
  std::vector<Entry> entries_;  // sorted by range.first, disjoint
};

}  // namespace skylink::netsvc
