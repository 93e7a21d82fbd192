#include "thompson_policy.hpp"

#include <cmath>
#include <limits>

#include "arm_checks.hpp"

namespace skylink::bandit_detail {

ThompsonPolicy::ThompsonPolicy(std::size_t arms, std::uint64_t seed, double prior_mean,
                               double prior_variance, double noise_variance)
    : arms_(arms), prior_mean_(prior_mean), rng_(seed), stats_(arms) {
  check_arm_count("thompson", arms);
  check_finite("thompson", "prior_mean", prior_mean);
  check_positive("thompson", "prior_variance", prior_variance);
  check_positive("thompson", "noise_variance", noise_variance);
  prior_precision_ = 1.0 / prior_variance;
  noise_precision_ = 1.0 / noise_variance;
}

std::size_t ThompsonPolicy::select(std::span<const std::size_t> feasible_arms) {
  check_feasible_arms("thompson", feasible_arms, arms_);
  // Normal prior N(mu0, 1/tau0) and n observations with sum S and noise precision tau give the
  // posterior N(mu_n, 1/tau_n) with tau_n = tau0 + n tau, mu_n = (tau0 mu0 + tau S) / tau_n
  // (the conjugate Normal update with known variance, e.g. Murphy, "Conjugate Bayesian analysis
  // of the Gaussian distribution", 2007). One sample per feasible arm, in ascending arm order.
  std::size_t best_arm = feasible_arms.front();
  double best_sample = -std::numeric_limits<double>::infinity();
  for (const std::size_t arm : feasible_arms) {
    const double n = static_cast<double>(stats_.count(arm));
    const double sum = n * stats_.mean(arm);
    const double precision = prior_precision_ + n * noise_precision_;
    const double mean = (prior_precision_ * prior_mean_ + noise_precision_ * sum) / precision;
    const double sample = mean + rng_.standard_normal() / std::sqrt(precision);
    if (sample > best_sample) {
      best_sample = sample;
      best_arm = arm;
    }
  }
  return best_arm;
}

void ThompsonPolicy::update(std::size_t arm, double reward) {
  check_update("thompson", arm, reward, arms_);
  stats_.add(arm, reward);
}

}  // namespace skylink::bandit_detail
