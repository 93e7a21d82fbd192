// Admission: what the service answers a registration (docs/dds.md, "Service",
// "Registrations"), as a pure function of plain facts, decided once per registration sample.
// The first rule that applies answers:
//   shutting_down  the service is stopping
//   not_allocated  the service allocates uav_ids (uav_id_owners.hpp) and this one is not the
//                  registering participant's identity's
//   wrong_writer   the uav_id is live and registered by another participant
//   answer_again   the same participant asks for the same mission while the UAV is live or done
//   invalid_field  a field of the registration is bad (check_registration)
//   conflicting    another mission for a live UAV of the same participant
//   capacity       max_uavs UAVs are live already
//   participant_quota  the registering participant holds max_uavs_per_participant live UAVs
//   fleet_cost     the live missions and this one would exceed max_live_path_vertices
//   new_mission    otherwise: the mission is built and the UAV admitted
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "skylink/dds/writer_identity.hpp"
#include "skylink/netsvc/service_stats.hpp"

namespace skylink::netsvc {

enum class Admission : std::uint8_t {
  shutting_down,
  not_allocated,
  wrong_writer,
  answer_again,
  invalid_field,
  conflicting,
  capacity,
  participant_quota,
  fleet_cost,
  new_mission
};
const char* admission_name(Admission admission);

struct AdmissionFacts {
  bool accepting = true;  // the service takes new UAVs
  // The uav_id allocation, when the service has one (service.uav_id_owners).
  bool allocation_applies = false;
  std::string identity;                     // the registering participant's; "" = unknown
  std::optional<std::string> allocated_to;  // the identity the uav_id is allocated to
  bool fields_ok = true;                    // check_registration found no bad field
  std::optional<UavState> existing;         // the state of the uav_id's record, if there is one
  bool same_owner = false;                  // the registering participant owns that record
  bool same_mission = false;                // and asks for the mission it flies (same_mission)
  std::uint64_t live_count = 0;             // registered + flying UAVs
  int max_uavs = 0;
  std::uint64_t participant_live_count = 0;  // of them, registered by the same participant
  int max_uavs_per_participant = 0;          // 0: max_uavs
  std::uint64_t live_path_vertices = 0;      // registration_path_vertices of the live UAVs
  std::uint64_t path_vertices = 0;           // of this registration
  std::uint64_t max_live_path_vertices = 0;  // 0: no bound
  // Only for the reason texts: the record's owner and the segment it waits for.
  dds::WriterGuid owner;
  dds::WriterGuid registrant;  // the registering writer
  std::size_t next_segment = 0;
};

Admission decide_admission(const AdmissionFacts& facts);

// The status reason code of the answer: REASON_OK for answer_again and new_mission.
std::uint16_t admission_reason_code(Admission admission);

// The reason text of a rejecting answer other than invalid_field (whose text is the field
// check's): what the facts say, e.g. "uav_id 7 is flown by another participant (<prefix>)".
std::string admission_reason(Admission admission, std::uint32_t uav_id,
                             const AdmissionFacts& facts);

}  // namespace skylink::netsvc
