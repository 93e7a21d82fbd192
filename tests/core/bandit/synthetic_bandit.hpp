// Synthetic bandits with known arm means for the policy tests, and a loop that plays a policy on
// one and records its arms and pseudo-regret. Randomness is std::mt19937_64 (its output is fixed
// by the C++ standard) with hand-written transforms, so every test is the same on every platform.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <random>
#include <vector>

#include "skylink/bandit/policy.hpp"

namespace skylink::bandit_test {

class TestRng {
 public:
  explicit TestRng(std::uint64_t seed) : engine_(seed) {}
  std::uint64_t bits() { return engine_(); }
  double uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  // Box-Muller on (0, 1] x [0, 1).
  double normal() {
    const double u1 = 1.0 - uniform01();
    const double u2 = uniform01();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.141592653589793 * u2);
  }

 private:
  std::mt19937_64 engine_;
};

// Arm means as a function of the round t (1-based), so stationary and switching bandits share
// one type. Rewards are Bernoulli(mean) or mean + N(0, noise_sd^2).
struct SyntheticBandit {
  std::function<std::vector<double>(std::uint64_t)> means_at;
  bool bernoulli = true;
  double noise_sd = 0.0;

  double draw(TestRng& rng, std::uint64_t t, std::size_t arm) const {
    const double mean = means_at(t)[arm];
    if (bernoulli) return rng.uniform01() < mean ? 1.0 : 0.0;
    return mean + noise_sd * rng.normal();
  }
};

inline SyntheticBandit stationary_bernoulli(std::vector<double> means) {
  return {[means](std::uint64_t) { return means; }, true, 0.0};
}

inline SyntheticBandit stationary_gaussian(std::vector<double> means, double noise_sd) {
  return {[means](std::uint64_t) { return means; }, false, noise_sd};
}

// Means switch to the next entry of `phases` every `period` rounds (cycling).
inline SyntheticBandit switching_bernoulli(std::vector<std::vector<double>> phases,
                                           std::uint64_t period) {
  return {[phases, period](std::uint64_t t) { return phases[((t - 1) / period) % phases.size()]; },
          true, 0.0};
}

struct PlayRecord {
  std::vector<std::size_t> arms;  // arms[t-1] = arm chosen in round t
  std::vector<double> regret;     // regret[t-1] = pseudo-regret after round t
  std::vector<std::size_t> best;  // best[t-1] = best feasible arm in round t
};

// Plays T rounds with all arms feasible. Pseudo-regret: sum over rounds of
// max_v mu_v(t) - mu_{arm_t}(t), from the known means (not from the drawn rewards).
inline PlayRecord play(SpeedPolicy& policy, const SyntheticBandit& bandit, std::size_t arms,
                       std::uint64_t rounds, std::uint64_t reward_seed) {
  TestRng rng(reward_seed);
  std::vector<std::size_t> all(arms);
  for (std::size_t k = 0; k < arms; ++k) all[k] = k;
  PlayRecord record;
  record.arms.reserve(rounds);
  record.regret.reserve(rounds);
  record.best.reserve(rounds);
  double regret = 0.0;
  for (std::uint64_t t = 1; t <= rounds; ++t) {
    const std::vector<double> means = bandit.means_at(t);
    const auto best =
        static_cast<std::size_t>(std::max_element(means.begin(), means.end()) - means.begin());
    const std::size_t arm = policy.select(all);
    policy.update(arm, bandit.draw(rng, t, arm));
    regret += means[best] - means[arm];
    record.arms.push_back(arm);
    record.regret.push_back(regret);
    record.best.push_back(best);
  }
  return record;
}

// Fraction of rounds first..last (1-based, inclusive) in which the best arm was played.
inline double best_arm_fraction(const PlayRecord& record, std::uint64_t first, std::uint64_t last) {
  std::uint64_t hits = 0;
  for (std::uint64_t t = first; t <= last; ++t) {
    if (record.arms[t - 1] == record.best[t - 1]) ++hits;
  }
  return static_cast<double>(hits) / static_cast<double>(last - first + 1);
}

}  // namespace skylink::bandit_test
