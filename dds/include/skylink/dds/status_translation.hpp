// RegistrationStatus, the service's answer to a Registration and the end of a flight, built in
// this one place: accepted with the echo of the mission, or rejected with a reason code and a
// text (docs/dds.md, "Service", "Registrations").
#pragma once

#include <cstdint>
#include <string>

#include "skylink/dds/writer_identity.hpp"
#include "skylink/statusPubSubTypes.h"

namespace skylink::dds {

// What an accepted status echoes of the mission the service will fly.
struct MissionEcho {
  std::uint32_t segments = 0;  // KPIs to expect
  double v_min_mps = 0.0;      // slowest speed of the speed set
  double v_max_mps = 0.0;      // fastest speed of the speed set
  double v_step_mps = 0.0;     // spacing of the speed set
};

// The key of a status instance: the uav_id and the DataWriter whose Registration it answers.
// Each registration has its own instance, so an answer to another participant's registration
// of the same uav_id never replaces an agent's own.
struct StatusKey {
  std::uint32_t uav_id = 0;
  WriterGuid registration_writer;
};

// accepted = true, REASON_OK, reason "".
msg::RegistrationStatus accepted_status(const StatusKey& key, const MissionEcho& echo);

// accepted = false with `reason_code` (msg::REASON_*). A reason longer than
// msg::MAX_REASON_LENGTH is cut to it with a visible "..." (fastddsgen's fixed_string would cut
// silently). The echo fields are 0.
msg::RegistrationStatus rejected_status(const StatusKey& key, std::uint16_t reason_code,
                                        const std::string& reason);

// The service's hello to a registration writer (status.idl): keyed (WRITER_HEARD_UAV_ID,
// `registration_writer`), accepted = false, REASON_WRITER_HEARD, the echo fields 0.
msg::RegistrationStatus writer_heard_status(const WriterGuid& registration_writer);

// Whether a status is a hello rather than an answer to a registration.
bool is_writer_heard(const msg::RegistrationStatus& status);

// A sample holding only the key, for unregister_instance.
msg::RegistrationStatus status_key_sample(const StatusKey& key);

// The registration writer a status answers.
WriterGuid registration_writer_of(const msg::RegistrationStatus& status);

}  // namespace skylink::dds
