// Segment kinematics under |dV/dt| <= a_max (Sky Limits paper, Eq. (constraint_acceleration)):
// constant acceleration s(t) = v0 t + a t^2 / 2 on the ramp, then constant speed.
#include "skylink/mobility/speed_profile.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace skylink {
namespace {

double ramp_distance(double v0_mps, double v1_mps, double a_max_mps2) {
  // |v1^2 - v0^2| / (2 a), factored to keep precision when v0 and v1 are close.
  return std::abs((v1_mps - v0_mps) * (v1_mps + v0_mps)) / (2.0 * a_max_mps2);
}

}  // namespace

bool is_reachable(double v0_mps, double v1_mps, double a_max_mps2, double length_m) {
  return ramp_distance(v0_mps, v1_mps, a_max_mps2) <= length_m + kReachSlack_m;
}

SpeedProfile SpeedProfile::make(double v0_mps, double v1_mps, double a_max_mps2, double length_m) {
  const bool valid = std::isfinite(v0_mps) && v0_mps >= 0.0 && std::isfinite(v1_mps) &&
                     v1_mps > 0.0 && std::isfinite(a_max_mps2) && a_max_mps2 > 0.0 &&
                     std::isfinite(length_m) && length_m >= 0.0;
  const std::string values = "v0=" + std::to_string(v0_mps) + " v1=" + std::to_string(v1_mps) +
                             " a_max=" + std::to_string(a_max_mps2) +
                             " L=" + std::to_string(length_m);
  if (!valid) {
    throw std::invalid_argument("SpeedProfile: need v0 >= 0, v1 > 0, a_max > 0, L >= 0; " + values);
  }
  if (!is_reachable(v0_mps, v1_mps, a_max_mps2, length_m)) {
    throw std::invalid_argument("SpeedProfile: v1 not reachable within the segment; " + values);
  }
  SpeedProfile profile;
  profile.v0_mps_ = v0_mps;
  profile.v1_mps_ = v1_mps;
  profile.length_m_ = length_m;
  profile.accel_mps2_ = v1_mps > v0_mps ? a_max_mps2 : (v1_mps < v0_mps ? -a_max_mps2 : 0.0);
  profile.ramp_distance_m_ = ramp_distance(v0_mps, v1_mps, a_max_mps2);
  profile.ramp_duration_s_ = std::abs(v1_mps - v0_mps) / a_max_mps2;
  profile.cruise_distance_m_ = std::max(0.0, length_m - profile.ramp_distance_m_);
  return profile;
}

double SpeedProfile::time_at_distance_s(double s_m) const {
  const double s = std::clamp(s_m, 0.0, length_m_);
  if (s >= ramp_distance_m_) return ramp_duration_s_ + (s - ramp_distance_m_) / v1_mps_;
  if (s <= 0.0) return 0.0;
  // Root of a t^2 / 2 + v0 t - s = 0 in the cancellation-free form
  // t = 2 s / (v0 + sqrt(v0^2 + 2 a s)); on the ramp v0^2 + 2 a s >= v1^2 > 0 and the
  // denominator is >= v0 when slowing down, > 0 when speeding up.
  const double radicand = std::max(0.0, v0_mps_ * v0_mps_ + 2.0 * accel_mps2_ * s);
  return 2.0 * s / (v0_mps_ + std::sqrt(radicand));
}

double SpeedProfile::speed_at_distance_mps(double s_m) const {
  const double s = std::clamp(s_m, 0.0, length_m_);
  if (s >= ramp_distance_m_) return v1_mps_;
  // v^2 = v0^2 + 2 a s on the ramp.
  return std::sqrt(std::max(0.0, v0_mps_ * v0_mps_ + 2.0 * accel_mps2_ * s));
}

double SpeedProfile::speed_at_time_mps(double t_s) const {
  const double t = std::clamp(t_s, 0.0, duration_s());
  if (t >= ramp_duration_s_) return v1_mps_;
  return v0_mps_ + accel_mps2_ * t;
}

double SpeedProfile::distance_at_time_m(double t_s) const {
  const double t = std::clamp(t_s, 0.0, duration_s());
  // s = v0 t + a t^2 / 2 on the ramp, then the cruise at v1.
  if (t >= ramp_duration_s_) {
    return std::min(length_m_, ramp_distance_m_ + v1_mps_ * (t - ramp_duration_s_));
  }
  return std::min(ramp_distance_m_, v0_mps_ * t + 0.5 * accel_mps2_ * t * t);
}

double SpeedProfile::energy_J(const RotaryWingPower& power) const {
  return power.ramp_energy_J(v0_mps_, v1_mps_, ramp_duration_s_) +
         power.power_W(v1_mps_) * (cruise_distance_m_ / v1_mps_);
}

std::vector<std::size_t> feasible_arms(const std::vector<double>& speeds_mps, double v0_mps,
                                       double a_max_mps2, double length_m) {
  std::vector<std::size_t> arms;
  for (std::size_t i = 0; i < speeds_mps.size(); ++i) {
    if (is_reachable(v0_mps, speeds_mps[i], a_max_mps2, length_m)) arms.push_back(i);
  }
  return arms;
}

}  // namespace skylink
