// The blind benchmark policy: a uniformly random feasible speed every segment.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "arm_statistics.hpp"
#include "bandit_rng.hpp"
#include "skylink/bandit/policy.hpp"

namespace skylink::bandit_detail {

class RandomPolicy final : public SpeedPolicy {
 public:
  RandomPolicy(std::size_t arms, std::uint64_t seed);

  std::string name() const override { return "random"; }
  std::size_t select(std::span<const std::size_t> feasible_arms) override;
  void update(std::size_t arm, double reward) override;
  std::vector<double> mean_rewards() const override { return stats_.means(); }
  std::vector<std::uint64_t> pull_counts() const override { return stats_.counts(); }

 private:
  std::size_t arms_;
  BanditRng rng_;
  ArmStatistics stats_;  // kept for logging only; the choice ignores rewards
};

}  // namespace skylink::bandit_detail
