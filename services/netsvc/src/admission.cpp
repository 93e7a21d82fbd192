#include "admission.hpp"

#include <string>

#include "fleet_text.hpp"
#include "skylink/statusPubSubTypes.h"

namespace skylink::netsvc {

const char* admission_name(Admission admission) {
  switch (admission) {
    case Admission::shutting_down:
      return "shutting_down";
    case Admission::not_allocated:
      return "not_allocated";
    case Admission::wrong_writer:
      return "wrong_writer";
    case Admission::answer_again:
      return "answer_again";
    case Admission::invalid_field:
      return "invalid_field";
    case Admission::conflicting:
      return "conflicting";
    case Admission::capacity:
      return "capacity";
    case Admission::participant_quota:
      return "participant_quota";
    case Admission::fleet_cost:
      return "fleet_cost";
    case Admission::new_mission:
      return "new_mission";
  }
  return "?";
}

Admission decide_admission(const AdmissionFacts& facts) {
  if (!facts.accepting) return Admission::shutting_down;
  if (facts.allocation_applies && facts.allocated_to != facts.identity) {
    return Admission::not_allocated;
  }
  const bool exists = facts.existing.has_value();
  const bool live = exists && is_live(*facts.existing);
  if (live && !facts.same_owner) return Admission::wrong_writer;
  if (exists && facts.same_owner && (live || *facts.existing == UavState::done) &&
      facts.same_mission) {
    return Admission::answer_again;
  }
  if (!facts.fields_ok) return Admission::invalid_field;
  if (live) return Admission::conflicting;
  if (facts.live_count >= static_cast<std::uint64_t>(facts.max_uavs)) return Admission::capacity;
  if (facts.max_uavs_per_participant > 0 &&
      facts.participant_live_count >= static_cast<std::uint64_t>(facts.max_uavs_per_participant)) {
    return Admission::participant_quota;
  }
  if (facts.max_live_path_vertices > 0 &&
      facts.live_path_vertices + facts.path_vertices > facts.max_live_path_vertices) {
    return Admission::fleet_cost;
  }
  return Admission::new_mission;
}

std::uint16_t admission_reason_code(Admission admission) {
  switch (admission) {
    case Admission::shutting_down:
      return msg::REASON_SHUTTING_DOWN;
    case Admission::not_allocated:
      return msg::REASON_NOT_ALLOCATED;
    case Admission::wrong_writer:
      return msg::REASON_WRONG_WRITER;
    case Admission::invalid_field:
      return msg::REASON_INVALID_FIELD;
    case Admission::conflicting:
      return msg::REASON_CONFLICTING_REREGISTRATION;
    case Admission::capacity:
    case Admission::participant_quota:
    case Admission::fleet_cost:
      return msg::REASON_CAPACITY;
    case Admission::answer_again:
    case Admission::new_mission:
      break;
  }
  return msg::REASON_OK;
}

std::string admission_reason(Admission admission, std::uint32_t uav_id,
                             const AdmissionFacts& facts) {
  const std::string uav = "uav_id " + std::to_string(uav_id);
  switch (admission) {
    case Admission::shutting_down:
      return "the service is shutting down";
    case Admission::not_allocated: {
      const std::string who = facts.identity.empty() ? std::string("an unknown participant")
                                                     : "'" + facts.identity + "'";
      return uav + " is allocated to " +
             (facts.allocated_to ? "'" + *facts.allocated_to + "'" : std::string("no identity")) +
             ", not to " + who + " (service.uav_id_owners)";
    }
    case Admission::wrong_writer:
      return uav + " is flown by another participant (" + prefix_text(facts.owner) + ")";
    case Admission::conflicting:
      return uav + " flies another mission that is not finished (" +
             std::string(facts.existing ? state_name(*facts.existing) : "?") + ", next segment " +
             std::to_string(facts.next_segment) + ")";
    case Admission::capacity:
      return "the service flies its maximum of " + std::to_string(facts.max_uavs) +
             " UAVs (service.max_uavs)";
    case Admission::participant_quota:
      return "the registering participant (" + prefix_text(facts.registrant) + ") flies " +
             std::to_string(facts.participant_live_count) + " UAVs, its quota of " +
             std::to_string(facts.max_uavs_per_participant) + " (service.max_uavs_per_participant)";
    case Admission::fleet_cost:
      return uav + " needs " + std::to_string(facts.path_vertices) + " path vertices; the live " +
             "missions hold " + std::to_string(facts.live_path_vertices) + " of at most " +
             std::to_string(facts.max_live_path_vertices) + " (service.max_live_path_vertices)";
    case Admission::invalid_field:
    case Admission::answer_again:
    case Admission::new_mission:
      break;
  }
  return "";
}

}  // namespace skylink::netsvc
