// The blind random benchmark: uniform over the feasible arms, linear regret, and a documented,
// platform-independent random stream.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "skylink/bandit/policy_factory.hpp"
#include "synthetic_bandit.hpp"

namespace skylink {
namespace {

using bandit_test::play;
using bandit_test::stationary_bernoulli;

// Pearson chi-square statistic of observed counts against equal expected counts.
double chi_square_uniform(const std::vector<std::uint64_t>& counts) {
  double total = 0.0;
  for (const auto count : counts) total += static_cast<double>(count);
  const double expected = total / static_cast<double>(counts.size());
  double statistic = 0.0;
  for (const auto count : counts) {
    const double d = static_cast<double>(count) - expected;
    statistic += d * d / expected;
  }
  return statistic;
}

TEST(RandomPolicy, FrequenciesAreUniformOverAllArms) {
  auto policy = make_random_policy(5, 2024);
  const std::vector<std::size_t> all{0, 1, 2, 3, 4};
  std::vector<std::uint64_t> counts(5, 0);
  for (int i = 0; i < 50'000; ++i) ++counts[policy->select(all)];
  // 4 degrees of freedom: P(chi2 > 30) is about 5e-6, a generous bound.
  EXPECT_LT(chi_square_uniform(counts), 30.0);
}

TEST(RandomPolicy, FrequenciesAreUniformOverTheFeasibleSubset) {
  auto policy = make_random_policy(6, 7);
  const std::vector<std::size_t> feasible{1, 3, 4};
  std::vector<std::uint64_t> counts(6, 0);
  for (int i = 0; i < 30'000; ++i) ++counts[policy->select(feasible)];
  EXPECT_EQ(counts[0] + counts[2] + counts[5], 0u);
  // 2 degrees of freedom: P(chi2 > 25) is about 4e-6.
  EXPECT_LT(chi_square_uniform({counts[1], counts[3], counts[4]}), 25.0);
}

TEST(RandomPolicy, RegretIsLinearInTheMeanGap) {
  // Each round costs the mean gap (0.8 + 0.6 + 0.4 + 0.2 + 0) / 5 = 0.4 in expectation, so
  // regret(T) = 0.4 T. The pseudo-regret's standard deviation is sqrt(T) * sd(gap) = 89 at
  // T = 1e5 (sd(gap) = 0.283), far inside the 2 % tolerance (800).
  const std::vector<double> means{0.1, 0.3, 0.5, 0.7, 0.9};
  const double mean_gap = 0.4;
  auto policy = make_random_policy(5, 99);
  const auto record = play(*policy, stationary_bernoulli(means), 5, 100'000, 5);
  EXPECT_NEAR(record.regret[9'999], 1e4 * mean_gap, 0.02 * 1e4 * mean_gap);
  EXPECT_NEAR(record.regret[99'999], 1e5 * mean_gap, 0.02 * 1e5 * mean_gap);
}

TEST(RandomPolicy, StreamIsTheDocumentedTransformOfMt19937_64) {
  // The documented draw: a std::mt19937_64 output `bits`, rejected if below 2^64 mod m, else
  // feasible[bits % m]. std::mt19937_64's output is fixed by the C++ standard, so this pins the
  // arm sequence on every platform.
  const std::uint64_t seed = 12345;
  const std::vector<std::size_t> feasible{0, 2, 3, 5, 7};  // m = 5
  const std::uint64_t m = feasible.size();
  const std::uint64_t threshold = (0 - m) % m;  // 2^64 mod 5 = 1
  ASSERT_EQ(threshold, 1u);
  std::mt19937_64 engine(seed);
  auto policy = make_random_policy(8, seed);
  for (int i = 0; i < 1'000; ++i) {
    std::uint64_t bits = engine();
    while (bits < threshold) bits = engine();
    ASSERT_EQ(policy->select(feasible), feasible[bits % m]) << "draw " << i;
  }
}

TEST(RandomPolicy, RecordsRewardsForLogging) {
  auto policy = make_random_policy(3, 1);
  policy->update(2, 0.5);
  policy->update(2, 1.0);
  EXPECT_EQ(policy->pull_counts(), (std::vector<std::uint64_t>{0, 0, 2}));
  EXPECT_DOUBLE_EQ(policy->mean_rewards()[2], 0.75);
}

}  // namespace
}  // namespace skylink
