// The reward of the paper's Eq. (reward):
//   r_v(t) = (beta_V + beta_D rho_D(t) - beta_H nbar_H(t)) (V(t) - V_min) / (V_max - V_min)
//            - beta_P (P_u(t) - P_min) / (P_max - P_min)
// with speed and power normalised to [0, 1] over the speed set V: P_min and P_max are the
// extremes of the power curve P(v) on V. nbar_H(t) is the running mean of handovers per
// segment up to and including t (Algorithm 1, line 6). With learning.beta_hof or beta_pp
// (the a3 handover model, docs/model.md Section 10.5) the reward also loses
//   beta_HOF n_HOF(t) + beta_PP n_PP(t),
// the segment's handover failures and ping-pongs; both default to 0, the paper's reward.
#pragma once

#include <vector>

#include "skylink/config/scenario.hpp"
#include "skylink/mission/segment_result.hpp"
#include "skylink/power/rotary_wing_power.hpp"

namespace skylink {

class RewardFunction {
 public:
  RewardFunction(const LearningConfig& learning, const std::vector<double>& speeds_mps,
                 const RotaryWingPower& power);

  // The reward of a flown segment given nbar_H(t).
  double reward(const SegmentResult& segment, double mean_handovers_per_segment) const;

  double normalised_speed(double speed_mps) const;
  double normalised_power(double power_W) const;
  double p_min_W() const { return p_min_W_; }
  double p_max_W() const { return p_max_W_; }

 private:
  LearningConfig learning_;
  double v_min_mps_, v_max_mps_;
  double p_min_W_, p_max_W_;
};

// nbar_H(t) = ((t - 1) nbar_H(t - 1) + n_HO(t)) / t   (paper Algorithm 1, line 6)
class HandoverAverage {
 public:
  double add(double handovers) {
    ++t_;
    mean_ += (handovers - mean_) / static_cast<double>(t_);
    return mean_;
  }
  double mean() const { return mean_; }

 private:
  std::size_t t_ = 0;
  double mean_ = 0.0;
};

}  // namespace skylink
