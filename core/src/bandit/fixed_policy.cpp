#include "fixed_policy.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "arm_checks.hpp"

namespace skylink::bandit_detail {

FixedPolicy::FixedPolicy(std::size_t arms, std::size_t arm) : arms_(arms), arm_(arm), stats_(arms) {
  check_arm_count("fixed", arms);
  if (arm >= arms) {
    throw std::invalid_argument("fixed: arm=" + std::to_string(arm) + ", allowed: 0.." +
                                std::to_string(arms - 1));
  }
}

std::size_t FixedPolicy::select(std::span<const std::size_t> feasible_arms) {
  check_feasible_arms("fixed", feasible_arms, arms_);
  // First feasible arm >= arm_; the nearest is it or its predecessor.
  const auto above = std::lower_bound(feasible_arms.begin(), feasible_arms.end(), arm_);
  if (above == feasible_arms.begin()) return *above;
  const std::size_t below = *(above - 1);
  if (above == feasible_arms.end()) return below;
  return (*above - arm_ < arm_ - below) ? *above : below;
}

void FixedPolicy::update(std::size_t arm, double reward) {
  check_update("fixed", arm, reward, arms_);
  stats_.add(arm, reward);
}

}  // namespace skylink::bandit_detail
