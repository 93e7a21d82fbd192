#include "skylink/bandit/policy_factory.hpp"

#include "discounted_ucb_policy.hpp"
#include "fixed_policy.hpp"
#include "random_policy.hpp"
#include "sliding_window_ucb_policy.hpp"
#include "thompson_policy.hpp"
#include "ucb_policy.hpp"

namespace skylink {

std::unique_ptr<SpeedPolicy> make_ucb_policy(std::size_t arms, double c) {
  return std::make_unique<bandit_detail::UcbPolicy>(arms, c);
}

std::unique_ptr<SpeedPolicy> make_random_policy(std::size_t arms, std::uint64_t seed) {
  return std::make_unique<bandit_detail::RandomPolicy>(arms, seed);
}

std::unique_ptr<SpeedPolicy> make_fixed_policy(std::size_t arms, std::size_t arm) {
  return std::make_unique<bandit_detail::FixedPolicy>(arms, arm);
}

std::unique_ptr<SpeedPolicy> make_sliding_window_ucb_policy(std::size_t arms, double c,
                                                            std::size_t window) {
  return std::make_unique<bandit_detail::SlidingWindowUcbPolicy>(arms, c, window);
}

std::unique_ptr<SpeedPolicy> make_discounted_ucb_policy(std::size_t arms, double c, double gamma) {
  return std::make_unique<bandit_detail::DiscountedUcbPolicy>(arms, c, gamma);
}

std::unique_ptr<SpeedPolicy> make_thompson_policy(std::size_t arms, std::uint64_t seed,
                                                  double prior_mean, double prior_variance,
                                                  double noise_variance) {
  return std::make_unique<bandit_detail::ThompsonPolicy>(arms, seed, prior_mean, prior_variance,
                                                         noise_variance);
}

}  // namespace skylink
