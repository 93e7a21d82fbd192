#include "discounted_ucb_policy.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "arm_checks.hpp"

namespace skylink::bandit_detail {

DiscountedUcbPolicy::DiscountedUcbPolicy(std::size_t arms, double c, double gamma)
    : arms_(arms),
      c_(c),
      gamma_(gamma),
      discounted_counts_(arms, 0.0),
      discounted_means_(arms, 0.0),
      total_counts_(arms, 0) {
  check_arm_count("d-ucb", arms);
  check_non_negative("d-ucb", "c", c);
  if (!(gamma > 0.0 && gamma <= 1.0)) {
    throw std::invalid_argument("d-ucb: gamma=" + std::to_string(gamma) + ", allowed: (0, 1]");
  }
}

std::size_t DiscountedUcbPolicy::select(std::span<const std::size_t> feasible_arms) {
  check_feasible_arms("d-ucb", feasible_arms, arms_);
  // An arm with zero weight (never pulled, or forgotten) has an infinite index: pick it first.
  for (const std::size_t arm : feasible_arms) {
    if (discounted_counts_[arm] == 0.0) return arm;
  }
  // Garivier & Moulines (2011), D-UCB index with xi = 2 and c in the role of their 2B:
  // mean_t(gamma, v) + c sqrt(2 ln n_t(gamma) / N_t(gamma, v)), n_t(gamma) = sum_v N_t(gamma, v)
  // over all arms. n_t >= 1 here since the latest observation has weight 1.
  double total_weight = 0.0;
  for (const double n : discounted_counts_) total_weight += n;
  const double log_total = std::log(total_weight);
  std::size_t best_arm = feasible_arms.front();
  double best_index = -std::numeric_limits<double>::infinity();
  for (const std::size_t arm : feasible_arms) {
    const double index =
        discounted_means_[arm] + c_ * std::sqrt(2.0 * log_total / discounted_counts_[arm]);
    if (index > best_index) {
      best_index = index;
      best_arm = arm;
    }
  }
  return best_arm;
}

void DiscountedUcbPolicy::update(std::size_t arm, double reward) {
  check_update("d-ucb", arm, reward, arms_);
  ++total_counts_[arm];
  // N_t(gamma, v) = sum_s gamma^(t-s) 1{arm_s = v}: age every weight by one observation. The
  // discounted mean is unchanged by ageing (sum and weight scale alike), so only the pulled arm's
  // mean moves. A weight that has decayed below the smallest normal double is set to zero (the
  // arm counts as forgotten) rather than left to crawl through subnormals.
  for (std::size_t v = 0; v < arms_; ++v) {
    discounted_counts_[v] *= gamma_;
    if (discounted_counts_[v] < std::numeric_limits<double>::min()) {
      discounted_counts_[v] = 0.0;
      discounted_means_[v] = 0.0;
    }
  }
  discounted_counts_[arm] += 1.0;
  discounted_means_[arm] += (reward - discounted_means_[arm]) / discounted_counts_[arm];
}

}  // namespace skylink::bandit_detail
