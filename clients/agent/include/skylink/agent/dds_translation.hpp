// The agent's DDS edge: the service's samples into the learner's terms, and the learner's
// choices and registrations into samples.
#pragma once

#include <cstdint>

#include "skylink/agent/agent_profile.hpp"
#include "skylink/agent/service_samples.hpp"
#include "skylink/commandPubSubTypes.h"
#include "skylink/kpiPubSubTypes.h"
#include "skylink/registrationPubSubTypes.h"
#include "skylink/statusPubSubTypes.h"

namespace skylink::agent {

ServiceStatus to_service_status(const msg::RegistrationStatus& sample);
SegmentKpi to_segment_kpi(const msg::LinkKpi& sample);
msg::SpeedCommand to_command(std::uint32_t uav_id, const SpeedChoice& choice);

// Protocol step 1: the scenario's uav section, its mission section with mission.seed =
// rd_seed, its link section's prb_uav and target rate, and no waypoints (the RD path).
// Throws InputError for what a Registration cannot carry (services/common to_dds).
msg::Registration make_registration(const AgentProfile& profile, std::uint32_t uav_id,
                                    std::uint64_t rd_seed);

}  // namespace skylink::agent
