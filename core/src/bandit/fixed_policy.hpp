// A constant-speed policy: the given arm, or the nearest feasible one when the acceleration
// limit rules it out (ties go to the lower arm, i.e. the slower speed).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "arm_statistics.hpp"
#include "skylink/bandit/policy.hpp"

namespace skylink::bandit_detail {

class FixedPolicy final : public SpeedPolicy {
 public:
  FixedPolicy(std::size_t arms, std::size_t arm);

  std::string name() const override { return "fixed"; }
  std::size_t select(std::span<const std::size_t> feasible_arms) override;
  void update(std::size_t arm, double reward) override;
  std::vector<double> mean_rewards() const override { return stats_.means(); }
  std::vector<std::uint64_t> pull_counts() const override { return stats_.counts(); }

 private:
  std::size_t arms_;
  std::size_t arm_;
  ArmStatistics stats_;  // kept for logging only
};

}  // namespace skylink::bandit_detail
