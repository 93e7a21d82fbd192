// What a mission is before it flies: the path, its m equal segments, the speed set V, the
// acceleration bound and the sampling (paper Section IV-B).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "skylink/config/scenario.hpp"
#include "skylink/mobility/trajectory.hpp"

namespace skylink {

struct MissionPlan {
  std::shared_ptr<const Trajectory> trajectory;
  double altitude_m = 150.0;
  std::vector<double> speeds_mps;  // V = {v_min, v_min + dv, ..., v_max}
  double a_max_mps2 = 5.0;
  std::size_t segments = 1;         // m
  double sample_spacing_m = 1.0;
  double initial_speed_mps = 1.0;   // the UAV enters the first segment at v_min
  std::uint64_t seed = 1;           // the mission seed the trajectory and policies derive from

  double segment_length_m() const { return trajectory->length_m() / static_cast<double>(segments); }
  // Arc length where segment k starts; segment m ends exactly at the path's end.
  double segment_start_m(std::size_t k) const;
};

// A random-direction path from the scenario's mission section and the given seed.
MissionPlan make_mission_plan(const Scenario& scenario, std::uint64_t seed);

// An explicit path (waypoints), with the scenario's segments, speeds and sampling.
MissionPlan make_mission_plan(const Scenario& scenario, Trajectory trajectory, std::uint64_t seed);

}  // namespace skylink
