#include "sliding_window_ucb_policy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "arm_checks.hpp"

namespace skylink::bandit_detail {

SlidingWindowUcbPolicy::SlidingWindowUcbPolicy(std::size_t arms, double c, std::size_t window)
    : arms_(arms),
      c_(c),
      window_(window),
      window_counts_(arms, 0),
      window_means_(arms, 0.0),
      total_counts_(arms, 0) {
  check_arm_count("sw-ucb", arms);
  check_non_negative("sw-ucb", "c", c);
  if (window == 0) throw std::invalid_argument("sw-ucb: window=0, allowed: >= 1");
}

std::size_t SlidingWindowUcbPolicy::select(std::span<const std::size_t> feasible_arms) {
  check_feasible_arms("sw-ucb", feasible_arms, arms_);
  ++round_;
  // An arm with no observation in the window has an infinite index: pick it first.
  for (const std::size_t arm : feasible_arms) {
    if (window_counts_[arm] == 0) return arm;
  }
  // Garivier & Moulines (2011), SW-UCB index with xi = 2 and c in the role of their B:
  // mean_t(window, v) + c sqrt(2 ln(min(t, window)) / N_t(window, v)). With window >= t this is
  // exactly Eq. (UCB) of the paper.
  const double log_horizon =
      std::log(static_cast<double>(std::min<std::uint64_t>(round_, window_)));
  std::size_t best_arm = feasible_arms.front();
  double best_index = -std::numeric_limits<double>::infinity();
  for (const std::size_t arm : feasible_arms) {
    const double n = static_cast<double>(window_counts_[arm]);
    const double index = window_means_[arm] + c_ * std::sqrt(2.0 * log_horizon / n);
    if (index > best_index) {
      best_index = index;
      best_arm = arm;
    }
  }
  return best_arm;
}

void SlidingWindowUcbPolicy::update(std::size_t arm, double reward) {
  check_update("sw-ucb", arm, reward, arms_);
  ++total_counts_[arm];
  // Running mean, added as in Algorithm 1 of the paper (so without evictions the means are
  // bit-identical to UCB's) and removed by the inverse step mean -= (r - mean) / (n - 1).
  history_.push_back({arm, reward});
  ++window_counts_[arm];
  window_means_[arm] += (reward - window_means_[arm]) / static_cast<double>(window_counts_[arm]);
  if (history_.size() > window_) {
    const Observation oldest = history_.front();
    history_.pop_front();
    std::uint64_t& n = window_counts_[oldest.arm];
    double& mean = window_means_[oldest.arm];
    --n;
    if (n == 0) {
      mean = 0.0;  // fully forgotten; reset so no rounding residue survives
    } else {
      mean -= (oldest.reward - mean) / static_cast<double>(n);
    }
  }
}

}  // namespace skylink::bandit_detail
