// What every UAV agent of one process shares: the effective scenario, the policy, the speed set
// and the reward function. Built once from the scenario (its uav, mission, link and learning
// sections) and the --policy / --beta-* / --c options.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "skylink/config/scenario.hpp"
#include "skylink/mission/policy_spec.hpp"
#include "skylink/mission/reward.hpp"
#include "skylink/power/rotary_wing_power.hpp"

namespace skylink::agent {

// Command-line overrides of the scenario's learning section; unset members keep it.
struct LearningOverrides {
  std::optional<double> beta_v, beta_d, beta_h, beta_p, c;
};

void apply_learning_overrides(LearningConfig& learning, const LearningOverrides& overrides);

struct AgentProfile {
  Scenario scenario;  // with the overrides applied
  PolicySpec policy;
  std::vector<double> speeds_mps;  // V of the scenario's uav section
  RotaryWingPower power;           // the scenario's propulsion model
  RewardFunction reward;           // paper Eq. (reward) over V and P(V)
  // Segment length as the protocol defines it for the first feasible set: path / segments.
  double segment_length_m = 0.0;
};

// Throws InputError when the scenario's speed set is empty or a fixed policy's speed is not
// in it (the same check as core's make_policy).
AgentProfile make_agent_profile(const Scenario& scenario, const PolicySpec& policy);

// The seed rule of skylink-agent: the i-th UAV of the process (i = uav_id - first_uav_id, the
// first being the smallest id of --uavs) flies rd_seed = seed_base + i (mod 2^64). Two
// processes with the same --seed-base and equally many UAVs fly the same trajectories.
std::uint64_t rd_seed_for(std::uint32_t uav_id, std::uint32_t first_uav_id,
                          std::uint64_t seed_base);

}  // namespace skylink::agent
