// Gaussian Thompson sampling (Thompson 1933; with Gaussian priors as in Agrawal & Goyal,
// AISTATS 2013): a conjugate Normal posterior per arm for rewards with known noise variance.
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

class ThompsonPolicy final : public SpeedPolicy {
 public:
  ThompsonPolicy(std::size_t arms, std::uint64_t seed, double prior_mean, double prior_variance,
                 double noise_variance);

  std::string name() const override { return "thompson"; }
  std::size_t select(std::span<const std::size_t> feasible_arms) override;
  void update(std::size_t arm, double reward) override;
  // Empirical means of the observed rewards (not the posterior means) and pull counts.
  std::vector<double> mean_rewards() const override { return stats_.means(); }
  std::vector<std::uint64_t> pull_counts() const override { return stats_.counts(); }

 private:
  std::size_t arms_;
  double prior_mean_;
  double prior_precision_ = 1.0;  // 1 / prior_variance
  double noise_precision_ = 1.0;  // 1 / noise_variance
  BanditRng rng_;
  ArmStatistics stats_;
};

}  // namespace skylink::bandit_detail
