// Sliding-window UCB (Garivier & Moulines 2011): hand-computed window statistics and index.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "skylink/bandit/policy_factory.hpp"
#include "synthetic_bandit.hpp"

namespace skylink {
namespace {

const std::vector<std::size_t> kBoth{0, 1};

TEST(SlidingWindowUcbPolicy, MeansCoverOnlyTheWindow) {
  auto policy = make_sliding_window_ucb_policy(2, 1.0, 3);
  for (const double reward : {1.0, 0.0, 0.5, 0.25}) policy->update(0, reward);
  // The window holds the last 3 observations 0.0, 0.5, 0.25: mean 0.75 / 3 = 0.25.
  EXPECT_DOUBLE_EQ(policy->mean_rewards()[0], 0.25);
  EXPECT_EQ(policy->pull_counts(), (std::vector<std::uint64_t>{4, 0}));
  EXPECT_EQ(policy->select(kBoth), 1u);  // arm 1 has no observation in the window
}

TEST(SlidingWindowUcbPolicy, ForgottenArmIsPickedFirst) {
  auto policy = make_sliding_window_ucb_policy(3, 1.0, 2);
  const std::vector<std::size_t> all{0, 1, 2};
  EXPECT_EQ(policy->select(all), 0u);
  policy->update(0, 1.0);
  EXPECT_EQ(policy->select(all), 1u);
  policy->update(1, 0.0);
  EXPECT_EQ(policy->select(all), 2u);
  policy->update(2, 0.0);
  // The window (2) now holds arms 1 and 2 only; arm 0, the best so far, is forgotten.
  EXPECT_DOUBLE_EQ(policy->mean_rewards()[0], 0.0);
  EXPECT_EQ(policy->select(all), 0u);
}

TEST(SlidingWindowUcbPolicy, BonusUsesTheLogOfMinOfRoundAndWindow) {
  // n0 = 4 with mean 1, n1 = 1 with mean 0. Plain UCB switches to arm 1 once ln t > 2, i.e.
  // t >= 8 (see UcbPolicy.RoundCounterCountsSelectCalls). With window 5 the log is capped at
  // ln 5 = 1.609 < 2, so SW-UCB stays on arm 0.
  auto policy = make_sliding_window_ucb_policy(2, 1.0, 5);
  for (int i = 0; i < 4; ++i) policy->update(0, 1.0);
  policy->update(1, 0.0);
  for (int t = 1; t <= 20; ++t) EXPECT_EQ(policy->select(kBoth), 0u) << "t=" << t;
}

TEST(SlidingWindowUcbPolicy, EqualsUcbWhileTheWindowHoldsEverything) {
  // With window >= T nothing is evicted, min(t, window) = t and the running means are computed
  // the same way, so the arm sequence must equal plain UCB's exactly.
  const auto bandit = bandit_test::stationary_bernoulli({0.2, 0.5, 0.45, 0.6});
  auto ucb = make_ucb_policy(4, 0.7);
  auto sw = make_sliding_window_ucb_policy(4, 0.7, 5'000);
  const auto ucb_record = bandit_test::play(*ucb, bandit, 4, 5'000, 3);
  const auto sw_record = bandit_test::play(*sw, bandit, 4, 5'000, 3);
  EXPECT_EQ(ucb_record.arms, sw_record.arms);
}

}  // namespace
}  // namespace skylink
