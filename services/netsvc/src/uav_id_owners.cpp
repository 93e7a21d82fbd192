#include "skylink/netsvc/uav_id_owners.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace skylink::netsvc {

namespace {

std::string field_of(const std::string& identity) {
  return "service.uav_id_owners." + identity;
}

struct Owned {
  dds::UavIdRange range;
  const std::string* identity;
};

}  // namespace

FieldErrors validate_uav_id_owners(const std::vector<UavIdAllocation>& allocations) {
  FieldErrors errors;
  std::vector<Owned> owned;
  for (const UavIdAllocation& a : allocations) {
    if (a.identity.empty() || a.identity.size() > kMaxIdentityLength) {
      errors.push_back({"service.uav_id_owners", "\"" + a.identity + "\"",
                        fmt::format("an identity (participant name) of 1 to {} characters",
                                    kMaxIdentityLength)});
      continue;
    }
    try {
      for (const dds::UavIdRange& r : dds::parse_uav_id_ranges(a.uav_ids)) {
        owned.push_back({r, &a.identity});
      }
    } catch (const std::invalid_argument&) {
      errors.push_back({field_of(a.identity), a.uav_ids,
                        "comma-separated ids or ranges first-last (first <= last), e.g. "
                        "\"1-5000,7000\""});
    }
  }
  std::sort(owned.begin(), owned.end(),
            [](const Owned& x, const Owned& y) { return x.range.first < y.range.first; });
  for (std::size_t i = 1; i < owned.size(); ++i) {
    const Owned& before = owned[i - 1];
    const Owned& now = owned[i];
    if (now.range.first <= before.range.last) {
      errors.push_back({field_of(*now.identity), dds::format_uav_id_range(now.range),
                        fmt::format("ids no other identity holds ({} overlaps {} of '{}')",
                                    dds::format_uav_id_range(now.range),
                                    dds::format_uav_id_range(before.range), *before.identity)});
    }
  }
  return errors;
}

UavIdOwners::UavIdOwners(const std::vector<UavIdAllocation>& allocations) {
  const FieldErrors errors = validate_uav_id_owners(allocations);
  if (!errors.empty()) {
    throw std::invalid_argument("UavIdOwners: " + errors.front().to_string());
  }
  for (const UavIdAllocation& a : allocations) {
    for (const dds::UavIdRange& r : dds::parse_uav_id_ranges(a.uav_ids)) {
      entries_.push_back({r, a.identity});
    }
  }
  std::sort(entries_.begin(), entries_.end(),
            [](const Entry& x, const Entry& y) { return x.range.first < y.range.first; });
}

std::optional<std::string> UavIdOwners::owner_of(std::uint32_t uav_id) const {
  // The last range starting at or below uav_id is the only candidate (ranges are disjoint).
  const auto after =
      std::upper_bound(entries_.begin(), entries_.end(), uav_id,
                       [](std::uint32_t id, const Entry& e) { return id < e.range.first; });
  if (after == entries_.begin()) return std::nullopt;
  const Entry& e = *(after - 1);
  if (uav_id > e.range.last) return std::nullopt;
  return e.identity;
}

}  // namespace skylink::netsvc
