// Kinematics of one path segment under the acceleration bound |dV/dt| <= a_max of the Sky
// Limits paper, Eq. (constraint_acceleration). The UAV enters the segment at v0 and the
// policy picks v1: it ramps at exactly a_max (up or down) from v0 to v1, over the ramp
// distance |v1^2 - v0^2| / (2 a_max), then cruises at v1 to the end of the segment.
#pragma once

#include <cstddef>
#include <vector>

#include "skylink/power/rotary_wing_power.hpp"

namespace skylink {

// Slack on the ramp distance, so that speeds on a grid reach each other exactly at the limit.
inline constexpr double kReachSlack_m = 1e-9;

// The ramp from v0 to v1 fits in the segment: |v1^2 - v0^2| / (2 a_max) <= L + 1e-9.
bool is_reachable(double v0_mps, double v1_mps, double a_max_mps2, double length_m);

class SpeedProfile {
 public:
  // Throws std::invalid_argument unless v0 >= 0, v1 > 0, a_max > 0, L >= 0 (all finite) and
  // the ramp is reachable. Within the slack the ramp may end up to 1e-9 m past L; it is kept
  // at exactly a_max and the cruise is then empty.
  static SpeedProfile make(double v0_mps, double v1_mps, double a_max_mps2, double length_m);

  double v_start_mps() const { return v0_mps_; }
  double v_end_mps() const { return v1_mps_; }
  double length_m() const { return length_m_; }
  // Signed: +a_max when speeding up, -a_max when slowing down, 0 when v0 == v1.
  double acceleration_mps2() const { return accel_mps2_; }
  double ramp_distance_m() const { return ramp_distance_m_; }
  double ramp_duration_s() const { return ramp_duration_s_; }
  double cruise_distance_m() const { return cruise_distance_m_; }
  // Ramp time |v1 - v0| / a_max plus cruise time (L - ramp distance) / v1.
  double duration_s() const { return ramp_duration_s_ + cruise_distance_m_ / v1_mps_; }

  // Position queries take s in [0, L] and t in [0, duration]; values outside are clamped.
  double time_at_distance_s(double s_m) const;
  double speed_at_distance_mps(double s_m) const;
  double speed_at_time_mps(double t_s) const;
  // Distance flown t_s after the segment start: the inverse of time_at_distance_s().
  double distance_at_time_m(double t_s) const;

  // Propulsion energy: the ramp integral of P(v(t)) plus P(v1) times the cruise time.
  double energy_J(const RotaryWingPower& power) const;

 private:
  SpeedProfile() = default;

  double v0_mps_ = 0.0;
  double v1_mps_ = 0.0;
  double length_m_ = 0.0;
  double accel_mps2_ = 0.0;
  double ramp_distance_m_ = 0.0;
  double ramp_duration_s_ = 0.0;
  double cruise_distance_m_ = 0.0;
};

// Indices (ascending) of the speeds reachable from v0 within the segment: the paper's
// subset V~ of Eq. (UCB).
std::vector<std::size_t> feasible_arms(const std::vector<double>& speeds_mps, double v0_mps,
                                       double a_max_mps2, double length_m);

}  // namespace skylink
