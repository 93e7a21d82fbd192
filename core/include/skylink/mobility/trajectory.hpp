// The UAV's horizontal path: a polyline parametrised by arc length. Paths come either from
// user-given waypoints or from the 3GPP random-direction pattern (TR 36.777, as the Sky
// Limits paper describes it in Section II-A).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "skylink/config/scenario.hpp"

namespace skylink {

struct Point2 {
  double x_m = 0.0;
  double y_m = 0.0;
};

class Trajectory {
 public:
  // Throws std::invalid_argument if there are no vertices or one is not finite. Repeated
  // vertices (zero-length legs) are allowed.
  explicit Trajectory(std::vector<Point2> vertices);

  double length_m() const { return cumulative_m_.back(); }
  // The point at arc length s from the first vertex, s clamped to [0, length]; O(log n).
  Point2 position_at(double s_m) const;
  const std::vector<Point2>& vertices() const { return vertices_; }

 private:
  std::vector<Point2> vertices_;
  std::vector<double> cumulative_m_;  // arc length at each vertex; front() == 0
};

// The trajectory's random draws come from Rng(Rng::derive_seed(seed, kTrajectoryRngStream)),
// so one mission seed can feed other, independent streams.
inline constexpr std::uint64_t kTrajectoryRngStream = 0x7472616A;  // "traj"

// Random-direction pattern: a start drawn uniformly in [-W/2, W/2] x [-H/2, H/2]
// (area_m = {W, H}, centred on 0), then straight legs of mission.leg_length_m in uniform
// random directions until mission.path_length_m in total. At the area edge:
//   "reflect": the motion is mirrored and the leg goes on, so the path stays inside;
//   "redraw":  the leg is cut at the edge and a new leg starts there, in a direction drawn
//              uniformly among those pointing into the area.
// Bit-reproducible for a given seed. Throws std::invalid_argument for a non-positive path,
// leg or area, or an unknown boundary rule.
Trajectory make_random_direction_trajectory(const MissionConfig& mission,
                                            const std::array<double, 2>& area_m,
                                            std::uint64_t seed);

}  // namespace skylink
