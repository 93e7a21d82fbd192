// Factories for the speed policies. Each throws std::invalid_argument, naming the parameter,
// its value and the allowed range, when a parameter is out of range.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>

#include "skylink/bandit/policy.hpp"

namespace skylink {

// UCB of the paper's Algorithm 1 and Eq. (UCB): after each feasible arm has been tried once
// (lowest untried feasible index first), picks argmax_v mean_v + c sqrt(2 ln t / n_v) over the
// feasible arms, ties to the lowest index; t counts select() calls from 1. c >= 0.
std::unique_ptr<SpeedPolicy> make_ucb_policy(std::size_t arms, double c);

// The blind benchmark: uniform over the feasible arms every round.
std::unique_ptr<SpeedPolicy> make_random_policy(std::size_t arms, std::uint64_t seed);

// Always `arm` if it is feasible; otherwise the feasible arm nearest to it (the lower on a tie),
// i.e. the speed closest to the wanted one that the acceleration limit allows. arm < arms.
std::unique_ptr<SpeedPolicy> make_fixed_policy(std::size_t arms, std::size_t arm);

// Sliding-window UCB (Garivier & Moulines, ALT 2011): only the last `window` observations count;
// index mean_v + c sqrt(2 ln(min(t, window)) / N_t(window, v)). Arms with no observation in the
// window are picked first. c >= 0, window >= 1.
std::unique_ptr<SpeedPolicy> make_sliding_window_ucb_policy(std::size_t arms, double c,
                                                            std::size_t window);

// Discounted UCB (Garivier & Moulines, ALT 2011): observation weights decay by gamma per
// observation; index mean_v + c sqrt(2 ln n_t(gamma) / N_t(gamma, v)). Arms with zero weight are
// picked first. c >= 0, 0 < gamma <= 1.
std::unique_ptr<SpeedPolicy> make_discounted_ucb_policy(std::size_t arms, double c, double gamma);

// Gaussian Thompson sampling: conjugate Normal posterior per arm (prior N(prior_mean,
// prior_variance), known noise_variance); each round samples every feasible arm's posterior and
// picks the argmax. Variances > 0.
std::unique_ptr<SpeedPolicy> make_thompson_policy(std::size_t arms, std::uint64_t seed,
                                                  double prior_mean = 0, double prior_variance = 1,
                                                  double noise_variance = 1);

}  // namespace skylink
