#include "skylink/agent/agent_profile.hpp"

#include "skylink/common/field_error.hpp"
#include "skylink/mobility/speed_set.hpp"

namespace skylink::agent {

void apply_learning_overrides(LearningConfig& learning, const LearningOverrides& overrides) {
  if (overrides.beta_v) learning.beta_v = *overrides.beta_v;
  if (overrides.beta_d) learning.beta_d = *overrides.beta_d;
  if (overrides.beta_h) learning.beta_h = *overrides.beta_h;
  if (overrides.beta_p) learning.beta_p = *overrides.beta_p;
  if (overrides.c) learning.c = *overrides.c;
}

namespace {

std::vector<double> speed_set_of(const UavConfig& uav) {
  try {
    return make_speed_set(uav.v_min_mps, uav.v_max_mps, uav.v_step_mps);
  } catch (const std::invalid_argument& e) {
    throw InputError({{"uav.v_min_mps/v_max_mps/v_step_mps", e.what(),
                       "finite, v_step > 0 and v_min <= v_max"}});
  }
}

}  // namespace

AgentProfile make_agent_profile(const Scenario& scenario, const PolicySpec& policy) {
  std::vector<double> speeds = speed_set_of(scenario.uav);
  RotaryWingPower power(scenario.uav.power);
  RewardFunction reward(scenario.learning, speeds, power);
  // Fails early (InputError) on a fixed speed outside V, before any UAV registers.
  (void)make_policy(policy, speeds, scenario.learning, scenario.mission.seed);
  const double segment_length_m =
      scenario.mission.path_length_m / static_cast<double>(scenario.mission.segments);
  return AgentProfile{scenario,          policy,          std::move(speeds), std::move(power),
                      std::move(reward), segment_length_m};
}

std::uint64_t rd_seed_for(std::uint32_t uav_id, std::uint32_t first_uav_id,
                          std::uint64_t seed_base) {
  return seed_base + (std::uint64_t{uav_id} - std::uint64_t{first_uav_id});
}

}  // namespace skylink::agent
