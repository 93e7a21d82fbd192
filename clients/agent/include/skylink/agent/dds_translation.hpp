// The agent's DDS edge, outbound: its registrations and its learner's choices as samples.
// (Inbound, UavAgent reads the service's samples itself and turns a KPI into core's
// SegmentResult with dds::to_core_segment.)
#pragma once

#include <cstdint>

#include "skylink/agent/agent_profile.hpp"
#include "skylink/agent/uav_agent.hpp"
#include "skylink/commandPubSubTypes.h"
#include "skylink/registrationPubSubTypes.h"

namespace skylink::agent {

msg::SpeedCommand to_command(std::uint32_t uav_id, const SpeedChoice& choice);

// Protocol step 1: the scenario's uav section, its mission section with mission.seed =
// rd_seed, its link section's prb_uav and target rate, and no waypoints (the RD path);
// batch_id 0 asks for the per-UAV topics, else for batched delivery in that batch.
// Throws InputError for what a Registration cannot carry (dds/ to_dds).
msg::Registration make_registration(const AgentProfile& profile, std::uint32_t uav_id,
                                    std::uint64_t rd_seed, std::uint32_t batch_id = 0);

}  // namespace skylink::agent
