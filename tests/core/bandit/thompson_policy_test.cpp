// Gaussian Thompson sampling on stationary Gaussian bandits.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "skylink/bandit/policy_factory.hpp"
#include "synthetic_bandit.hpp"

namespace skylink {
namespace {

using bandit_test::best_arm_fraction;
using bandit_test::play;

// Means 0, 0.5, 1, 0.8 with noise sd 0.5; the policy keeps its default noise variance 1, so it
// is not told the true noise. Smallest gap 0.2.
const std::vector<double> kMeans{0.0, 0.5, 1.0, 0.8};
constexpr double kNoiseSd = 0.5;
constexpr double kSmallestGap = 0.2;

TEST(ThompsonPolicy, PlaysTheBestArmOnAStationaryGaussianBandit) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    auto policy = make_thompson_policy(4, seed);
    const auto record =
        play(*policy, bandit_test::stationary_gaussian(kMeans, kNoiseSd), 4, 20'000, 200 + seed);
    EXPECT_GT(best_arm_fraction(record, 10'001, 20'000), 0.9) << "seed=" << seed;
  }
}

TEST(ThompsonPolicy, RegretIsSublinear) {
  // Averaged over 4 seeds: ten times the rounds must cost far less than ten times the regret,
  // and the regret must stay far below the linear T * smallest gap.
  const int seeds = 4;
  double regret_2e3 = 0.0;
  double regret_2e4 = 0.0;
  for (int seed = 1; seed <= seeds; ++seed) {
    auto policy = make_thompson_policy(4, static_cast<std::uint64_t>(seed));
    const auto record = play(*policy, bandit_test::stationary_gaussian(kMeans, kNoiseSd), 4, 20'000,
                             static_cast<std::uint64_t>(300 + seed));
    regret_2e3 += record.regret[1'999] / seeds;
    regret_2e4 += record.regret[19'999] / seeds;
  }
  EXPECT_GT(regret_2e3, 0.0);
  EXPECT_LT(regret_2e4, 3.0 * regret_2e3);
  EXPECT_LT(regret_2e4, 0.05 * 2e4 * kSmallestGap);
}

// Fraction of `rounds` select() calls (no updates in between) that return arm 1 of {0, 1}.
double arm_one_fraction(SpeedPolicy& policy, int rounds) {
  const std::vector<std::size_t> both{0, 1};
  int ones = 0;
  for (int i = 0; i < rounds; ++i) ones += policy.select(both) == 1 ? 1 : 0;
  return static_cast<double>(ones) / rounds;
}

TEST(ThompsonPolicy, SamplesTheConjugatePosterior) {
  // Prior N(0, 1), noise variance 1. Arm 0 after 100 rewards of 1: posterior N(100/101, 1/101);
  // arm 1 untried: N(0, 1). P(arm 1 wins) = Phi(-(100/101) / sqrt(1 + 1/101)) = Phi(-0.98523)
  // = 0.1623 (normal table). 20,000 draws: sd 0.0026.
  auto policy = make_thompson_policy(2, 21);
  for (int i = 0; i < 100; ++i) policy->update(0, 1.0);
  EXPECT_NEAR(arm_one_fraction(*policy, 20'000), 0.1623, 0.015);
  EXPECT_DOUBLE_EQ(policy->mean_rewards()[0], 1.0);  // empirical, not posterior, means
  EXPECT_EQ(policy->pull_counts(), (std::vector<std::uint64_t>{100, 0}));
}

TEST(ThompsonPolicy, ConfidentPriorOutweighsTheData) {
  // Prior N(0, 1e-6), noise variance 1. Arm 0 after 100 rewards of 1: precision 1e6 + 100,
  // posterior N(100 / (1e6 + 100), 1 / (1e6 + 100)) = N(9.999e-5, 9.999e-7); arm 1: N(0, 1e-6).
  // P(arm 1 wins) = Phi(-9.999e-5 / sqrt(1.9999e-6)) = Phi(-0.0707) = 0.4718.
  auto policy = make_thompson_policy(2, 22, 0.0, 1e-6, 1.0);
  for (int i = 0; i < 100; ++i) policy->update(0, 1.0);
  EXPECT_NEAR(arm_one_fraction(*policy, 20'000), 0.4718, 0.015);
}

TEST(ThompsonPolicy, SingleFeasibleArmIsAlwaysChosen) {
  auto policy = make_thompson_policy(5, 8);
  const std::vector<std::size_t> only{3};
  for (int i = 0; i < 100; ++i) ASSERT_EQ(policy->select(only), 3u);
}

}  // namespace
}  // namespace skylink
