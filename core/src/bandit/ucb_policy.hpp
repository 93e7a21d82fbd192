// UCB speed policy of the paper's Algorithm 1 and Eq. (UCB).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "arm_statistics.hpp"
#include "skylink/bandit/policy.hpp"

namespace skylink::bandit_detail {

class UcbPolicy final : public SpeedPolicy {
 public:
  UcbPolicy(std::size_t arms, double c);

  std::string name() const override { return "ucb"; }
  std::size_t select(std::span<const std::size_t> feasible_arms) override;
  void update(std::size_t arm, double reward) override;
  std::vector<double> mean_rewards() const override { return stats_.means(); }
  std::vector<std::uint64_t> pull_counts() const override { return stats_.counts(); }

 private:
  std::size_t arms_;
  double c_;
  std::uint64_t round_ = 0;  // t of Eq. (UCB): the number of select() calls so far
  ArmStatistics stats_;
};

}  // namespace skylink::bandit_detail
