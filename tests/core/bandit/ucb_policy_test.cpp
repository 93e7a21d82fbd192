// UCB of the paper's Algorithm 1 / Eq. (UCB): hand-computed decisions and convergence on a
// stationary Bernoulli bandit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <vector>

#include "skylink/bandit/policy_factory.hpp"
#include "synthetic_bandit.hpp"

namespace skylink {
namespace {

using bandit_test::best_arm_fraction;
using bandit_test::play;
using bandit_test::stationary_bernoulli;

const std::vector<std::size_t> kAllThree{0, 1, 2};

TEST(UcbPolicy, InitialRoundTriesEachArmOnceInIndexOrder) {
  auto policy = make_ucb_policy(6, 1.0);
  const std::vector<std::size_t> all{0, 1, 2, 3, 4, 5};
  // Rewards that would make a greedy policy stick to arm 0 must not change the initial round.
  const std::vector<double> rewards{1.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  for (std::size_t k = 0; k < all.size(); ++k) {
    ASSERT_EQ(policy->select(all), k);
    policy->update(k, rewards[k]);
  }
  EXPECT_EQ(policy->pull_counts(), (std::vector<std::uint64_t>{1, 1, 1, 1, 1, 1}));
}

TEST(UcbPolicy, InitialRoundTriesUntriedFeasibleArmsFirst) {
  auto policy = make_ucb_policy(5, 1.0);
  const std::vector<std::size_t> low{2, 3};
  EXPECT_EQ(policy->select(low), 2u);
  policy->update(2, 1.0);
  EXPECT_EQ(policy->select(low), 3u);
  policy->update(3, 1.0);
  // Arms 0, 1 and 4 become feasible: each is tried once, lowest index first.
  const std::vector<std::size_t> all{0, 1, 2, 3, 4};
  for (const std::size_t expected : {0u, 1u, 4u}) {
    EXPECT_EQ(policy->select(all), expected);
    policy->update(expected, 0.0);
  }
}

TEST(UcbPolicy, FollowsHandComputedIndices) {
  // c = 1, rewards exact in binary so that the tie in round 7 is exact.
  auto policy = make_ucb_policy(3, 1.0);
  const std::vector<double> first{0.25, 0.75, 0.5};
  for (std::size_t k = 0; k < 3; ++k) {
    ASSERT_EQ(policy->select(kAllThree), k);
    policy->update(k, first[k]);
  }
  // t=4: all n=1, equal bonus sqrt(2 ln 4) -> the largest mean, arm 1. Its mean becomes
  // 0.75 + (0.25 - 0.75)/2 = 0.5.
  EXPECT_EQ(policy->select(kAllThree), 1u);
  policy->update(1, 0.25);
  // t=5: arm0 0.25 + sqrt(2 ln 5) = 2.0441; arm1 0.5 + sqrt(2 ln 5 / 2) = 1.7686;
  //      arm2 0.5 + sqrt(2 ln 5) = 2.2941 -> arm 2.
  EXPECT_EQ(policy->select(kAllThree), 2u);
  policy->update(2, 0.5);
  // t=6: arm0 0.25 + sqrt(2 ln 6) = 2.1430; arms 1, 2: 0.5 + sqrt(ln 6) = 1.8386 -> arm 0.
  EXPECT_EQ(policy->select(kAllThree), 0u);
  policy->update(0, 0.75);
  // t=7: every mean is 0.5 and every n is 2: an exact tie goes to the lowest index.
  EXPECT_EQ(policy->select(kAllThree), 0u);
  const std::vector<double> means = policy->mean_rewards();
  ASSERT_EQ(means.size(), 3u);
  for (const double mean : means) EXPECT_DOUBLE_EQ(mean, 0.5);
  EXPECT_EQ(policy->pull_counts(), (std::vector<std::uint64_t>{2, 2, 2}));
}

TEST(UcbPolicy, RoundCounterCountsSelectCalls) {
  // n0 = 4 with mean 1, n1 = 1 with mean 0, fed without select() calls, so the first select()
  // is t = 1. Arm 1 wins iff sqrt(2 ln t) - sqrt(2 ln t / 4) > 1, i.e. ln t > 2, t >= 8:
  // t=7: 1 + sqrt(2 ln 7 / 4) = 1.98637 > sqrt(2 ln 7) = 1.97276;
  // t=8: 1 + sqrt(2 ln 8 / 4) = 2.01967 < sqrt(2 ln 8) = 2.03934.
  auto policy = make_ucb_policy(2, 1.0);
  for (int i = 0; i < 4; ++i) policy->update(0, 1.0);
  policy->update(1, 0.0);
  const std::vector<std::size_t> both{0, 1};
  for (int t = 1; t <= 7; ++t) EXPECT_EQ(policy->select(both), 0u) << "t=" << t;
  EXPECT_EQ(policy->select(both), 1u);
}

TEST(UcbPolicy, ZeroExplorationIsGreedyAfterTheInitialRound) {
  auto policy = make_ucb_policy(3, 0.0);
  const std::vector<double> rewards{0.25, 0.75, 0.5};
  for (std::size_t k = 0; k < 3; ++k) {
    ASSERT_EQ(policy->select(kAllThree), k);
    policy->update(k, rewards[k]);
  }
  for (int i = 0; i < 10; ++i) {
    ASSERT_EQ(policy->select(kAllThree), 1u);
    policy->update(1, 0.75);
  }
}

TEST(UcbPolicy, PlaysTheBestArmOnAStationaryBandit) {
  // Bernoulli means 0.1..0.9, c = 1 (UCB1 for rewards in [0, 1]).
  const std::vector<double> means{0.1, 0.3, 0.5, 0.7, 0.9};
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    auto policy = make_ucb_policy(5, 1.0);
    const auto record = play(*policy, stationary_bernoulli(means), 5, 20'000, seed);
    EXPECT_GT(best_arm_fraction(record, 10'001, 20'000), 0.9) << "seed=" << seed;
  }
}

TEST(UcbPolicy, RegretGrowsLogarithmically) {
  // Pseudo-regret from the known means, averaged over 5 reward seeds. For UCB it grows like
  // ln T (Auer et al. 2002), so regret(T)/ln(T) must level off, and it must stay far below the
  // linear regret T * gap of a policy that keeps playing a suboptimal arm (smallest gap 0.2).
  const std::vector<double> means{0.1, 0.3, 0.5, 0.7, 0.9};
  const double smallest_gap = 0.2;
  const int seeds = 5;
  double regret_1e3 = 0.0;
  double regret_1e4 = 0.0;
  double regret_1e5 = 0.0;
  for (int seed = 1; seed <= seeds; ++seed) {
    auto policy = make_ucb_policy(5, 1.0);
    const auto record = play(*policy, stationary_bernoulli(means), 5, 100'000,
                             static_cast<std::uint64_t>(100 + seed));
    regret_1e3 += record.regret[999] / seeds;
    regret_1e4 += record.regret[9'999] / seeds;
    regret_1e5 += record.regret[99'999] / seeds;
  }
  EXPECT_GT(regret_1e3, 0.0);
  EXPECT_LT(regret_1e3, regret_1e4);
  EXPECT_LT(regret_1e4, regret_1e5);
  EXPECT_LE(regret_1e4 / std::log(1e4), 1.5 * regret_1e3 / std::log(1e3));
  EXPECT_LE(regret_1e5 / std::log(1e5), 1.5 * regret_1e4 / std::log(1e4));
  EXPECT_LT(regret_1e5, 0.05 * 1e5 * smallest_gap);
}

}  // namespace
}  // namespace skylink
