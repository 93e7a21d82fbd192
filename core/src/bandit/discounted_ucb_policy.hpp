// Discounted UCB (D-UCB) of Garivier & Moulines, "On upper-confidence bound policies for
// switching bandit problems", ALT 2011: UCB with observation weights decaying by gamma per
// observation, so the policy tracks reward means that change over the mission.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "skylink/bandit/policy.hpp"

namespace skylink::bandit_detail {

class DiscountedUcbPolicy final : public SpeedPolicy {
 public:
  DiscountedUcbPolicy(std::size_t arms, double c, double gamma);

  std::string name() const override { return "d-ucb"; }
  std::size_t select(std::span<const std::size_t> feasible_arms) override;
  void update(std::size_t arm, double reward) override;
  // Discounted means (0 for an arm with zero weight); counts are totals since the start.
  std::vector<double> mean_rewards() const override { return discounted_means_; }
  std::vector<std::uint64_t> pull_counts() const override { return total_counts_; }

 private:
  std::size_t arms_;
  double c_;
  double gamma_;
  std::vector<double> discounted_counts_;  // N_t(gamma, v)
  std::vector<double> discounted_means_;   // mean_t(gamma, v)
  std::vector<std::uint64_t> total_counts_;
};

}  // namespace skylink::bandit_detail
