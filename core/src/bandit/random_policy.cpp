#include "random_policy.hpp"

#include "arm_checks.hpp"

namespace skylink::bandit_detail {

RandomPolicy::RandomPolicy(std::size_t arms, std::uint64_t seed)
    : arms_(arms), rng_(seed), stats_(arms) {
  check_arm_count("random", arms);
}

std::size_t RandomPolicy::select(std::span<const std::size_t> feasible_arms) {
  check_feasible_arms("random", feasible_arms, arms_);
  return feasible_arms[rng_.uniform_index(feasible_arms.size())];
}

void RandomPolicy::update(std::size_t arm, double reward) {
  check_update("random", arm, reward, arms_);
  stats_.add(arm, reward);
}

}  // namespace skylink::bandit_detail
