#include "skylink/mission/reward.hpp"

#include <algorithm>

namespace skylink {

RewardFunction::RewardFunction(const LearningConfig& learning,
                               const std::vector<double>& speeds_mps, const RotaryWingPower& power)
    : learning_(learning),
      v_min_mps_(speeds_mps.front()),
      v_max_mps_(speeds_mps.back()),
      p_min_W_(power.power_W(speeds_mps.front())),
      p_max_W_(p_min_W_) {
  for (double v : speeds_mps) {
    p_min_W_ = std::min(p_min_W_, power.power_W(v));
    p_max_W_ = std::max(p_max_W_, power.power_W(v));
  }
}

double RewardFunction::normalised_speed(double speed_mps) const {
  return v_max_mps_ > v_min_mps_ ? (speed_mps - v_min_mps_) / (v_max_mps_ - v_min_mps_) : 0.0;
}

double RewardFunction::normalised_power(double power_W) const {
  return p_max_W_ > p_min_W_ ? (power_W - p_min_W_) / (p_max_W_ - p_min_W_) : 0.0;
}

double RewardFunction::reward(const SegmentResult& segment,
                              double mean_handovers_per_segment) const {
  const double gain = learning_.beta_v + learning_.beta_d * segment.rho_d -
                      learning_.beta_h * mean_handovers_per_segment;
  const double paper = gain * normalised_speed(segment.speed_mps) -
                       learning_.beta_p * normalised_power(segment.mean_power_W);
  if (learning_.beta_hof == 0.0 && learning_.beta_pp == 0.0) return paper;
  // The a3 model's events, per segment (docs/model.md Section 10.5).
  return paper - learning_.beta_hof * segment.ho_failures - learning_.beta_pp * segment.ping_pongs;
}

}  // namespace skylink
