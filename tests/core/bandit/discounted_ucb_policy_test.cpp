// Discounted UCB (Garivier & Moulines 2011): hand-computed discounted statistics and index.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "skylink/bandit/policy_factory.hpp"
#include "synthetic_bandit.hpp"

namespace skylink {
namespace {

const std::vector<std::size_t> kBoth{0, 1};

// gamma = 0.5; arm 0 gets rewards 1 then 0, arm 1 gets 0.5:
//   N0 = 0.5^2 + 0.5 = 0.75, mean0 = (0.25 * 1 + 0.5 * 0) / 0.75 = 1/3,
//   N1 = 1, mean1 = 0.5, n = N0 + N1 = 1.75.
void feed_hand_example(SpeedPolicy& policy) {
  policy.update(0, 1.0);
  policy.update(0, 0.0);
  policy.update(1, 0.5);
}

TEST(DiscountedUcbPolicy, MeansAreDiscounted) {
  auto policy = make_discounted_ucb_policy(2, 1.0, 0.5);
  policy->update(0, 1.0);
  policy->update(0, 0.0);
  // (0.5 * 1 + 1 * 0) / (0.5 + 1) = 1/3; an undiscounted mean would be 0.5.
  EXPECT_DOUBLE_EQ(policy->mean_rewards()[0], 1.0 / 3.0);
  EXPECT_EQ(policy->select(kBoth), 1u);  // arm 1 untried
}

TEST(DiscountedUcbPolicy, SmallExplorationPrefersTheBetterDiscountedMean) {
  // c = 0.5: arm0 1/3 + 0.5 sqrt(2 ln 1.75 / 0.75) = 0.3333 + 0.6108 = 0.9441;
  //          arm1 0.5 + 0.5 sqrt(2 ln 1.75 / 1) = 0.5 + 0.5290 = 1.0290 -> arm 1.
  auto policy = make_discounted_ucb_policy(2, 0.5, 0.5);
  feed_hand_example(*policy);
  EXPECT_EQ(policy->select(kBoth), 1u);
}

TEST(DiscountedUcbPolicy, LargeExplorationPrefersTheLessWeightedArm) {
  // c = 2: arm0 0.3333 + 2 * 1.2216 = 2.7765; arm1 0.5 + 2 * 1.0579 = 2.6158 -> arm 0.
  auto policy = make_discounted_ucb_policy(2, 2.0, 0.5);
  feed_hand_example(*policy);
  EXPECT_EQ(policy->select(kBoth), 0u);
}

TEST(DiscountedUcbPolicy, FullyForgottenArmIsPickedFirst) {
  // gamma = 1e-200: after two more observations arm 0's weight is 1e-400, below the smallest
  // normal double, so it counts as forgotten (weight and mean zero) and is tried first.
  auto policy = make_discounted_ucb_policy(2, 1.0, 1e-200);
  policy->update(0, 1.0);
  policy->update(1, 0.0);
  EXPECT_DOUBLE_EQ(policy->mean_rewards()[0], 1.0);  // weight 1e-200 is still a normal double
  policy->update(1, 0.0);
  EXPECT_DOUBLE_EQ(policy->mean_rewards()[0], 0.0);
  EXPECT_EQ(policy->select(kBoth), 0u);
  EXPECT_EQ(policy->pull_counts(), (std::vector<std::uint64_t>{1, 2}));
}

TEST(DiscountedUcbPolicy, NoDiscountGivesThePlainMeans) {
  // gamma = 1: N_t counts pulls and the discounted mean is Algorithm 1's running mean.
  auto ducb = make_discounted_ucb_policy(3, 1.0, 1.0);
  auto ucb = make_ucb_policy(3, 1.0);
  bandit_test::TestRng rng(11);
  for (int i = 0; i < 1'000; ++i) {
    const auto arm = static_cast<std::size_t>(rng.bits() % 3);
    const double reward = rng.uniform01();
    ducb->update(arm, reward);
    ucb->update(arm, reward);
  }
  EXPECT_EQ(ducb->mean_rewards(), ucb->mean_rewards());
  EXPECT_EQ(ducb->pull_counts(), ucb->pull_counts());
}

}  // namespace
}  // namespace skylink
