#include "skylink/mission/mission_plan.hpp"

#include "skylink/mobility/speed_set.hpp"

namespace skylink {

double MissionPlan::segment_start_m(std::size_t k) const {
  if (k >= segments) return trajectory->length_m();
  return trajectory->length_m() * static_cast<double>(k) / static_cast<double>(segments);
}

MissionPlan make_mission_plan(const Scenario& scenario, Trajectory trajectory, std::uint64_t seed) {
  MissionPlan plan;
  plan.trajectory = std::make_shared<const Trajectory>(std::move(trajectory));
  plan.altitude_m = scenario.uav.altitude_m;
  plan.speeds_mps =
      make_speed_set(scenario.uav.v_min_mps, scenario.uav.v_max_mps, scenario.uav.v_step_mps);
  plan.a_max_mps2 = scenario.uav.a_max_mps2;
  plan.segments = static_cast<std::size_t>(scenario.mission.segments);
  plan.sample_spacing_m = scenario.mission.sample_spacing_m;
  plan.initial_speed_mps = plan.speeds_mps.front();
  plan.seed = seed;
  return plan;
}

MissionPlan make_mission_plan(const Scenario& scenario, std::uint64_t seed) {
  return make_mission_plan(
      scenario,
      make_random_direction_trajectory(scenario.mission, scenario.network.area_m, seed), seed);
}

}  // namespace skylink
