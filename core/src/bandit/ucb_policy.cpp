#include "ucb_policy.hpp"

#include <cmath>
#include <limits>

#include "arm_checks.hpp"

namespace skylink::bandit_detail {

UcbPolicy::UcbPolicy(std::size_t arms, double c) : arms_(arms), c_(c), stats_(arms) {
  check_arm_count("ucb", arms);
  check_non_negative("ucb", "c", c);
}

std::size_t UcbPolicy::select(std::span<const std::size_t> feasible_arms) {
  check_feasible_arms("ucb", feasible_arms, arms_);
  ++round_;
  // Algorithm 1, lines 3-10: each arm once, in index order. Restricted to the feasible arms so
  // the acceleration limit holds; an arm that was infeasible so far is tried when it first
  // becomes feasible.
  for (const std::size_t arm : feasible_arms) {
    if (stats_.count(arm) == 0) return arm;
  }
  // Eq. (UCB): argmax over V~ of r_v + c sqrt(2 ln t / n_v); the strict '>' keeps the lowest
  // index on ties because feasible_arms is ascending.
  const double log_t = std::log(static_cast<double>(round_));
  std::size_t best_arm = feasible_arms.front();
  double best_index = -std::numeric_limits<double>::infinity();
  for (const std::size_t arm : feasible_arms) {
    const double n = static_cast<double>(stats_.count(arm));
    const double index = stats_.mean(arm) + c_ * std::sqrt(2.0 * log_t / n);
    if (index > best_index) {
      best_index = index;
      best_arm = arm;
    }
  }
  return best_arm;
}

void UcbPolicy::update(std::size_t arm, double reward) {
  check_update("ucb", arm, reward, arms_);
  stats_.add(arm, reward);
}

}  // namespace skylink::bandit_detail
