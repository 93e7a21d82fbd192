// The fixed-speed policy: the wanted arm, or the nearest feasible one (lower on ties).
#include <gtest/gtest.h>

#include <cstddef>
#include <vector>

#include "skylink/bandit/policy_factory.hpp"

namespace skylink {
namespace {

TEST(FixedPolicy, PlaysTheGivenArmWhenFeasible) {
  auto policy = make_fixed_policy(6, 3);
  EXPECT_EQ(policy->select(std::vector<std::size_t>{0, 1, 2, 3, 4, 5}), 3u);
  EXPECT_EQ(policy->select(std::vector<std::size_t>{3}), 3u);
  EXPECT_EQ(policy->select(std::vector<std::size_t>{2, 3, 4}), 3u);
}

TEST(FixedPolicy, FallsBackToTheNearestFeasibleArm) {
  auto policy = make_fixed_policy(8, 3);
  EXPECT_EQ(policy->select(std::vector<std::size_t>{0, 1}), 1u);     // all below
  EXPECT_EQ(policy->select(std::vector<std::size_t>{5, 6, 7}), 5u);  // all above
  EXPECT_EQ(policy->select(std::vector<std::size_t>{0, 5}), 5u);     // distance 3 vs 2
  EXPECT_EQ(policy->select(std::vector<std::size_t>{1, 4}), 4u);     // distance 2 vs 1
}

TEST(FixedPolicy, BreaksDistanceTiesTowardTheLowerArm) {
  auto policy = make_fixed_policy(8, 3);
  EXPECT_EQ(policy->select(std::vector<std::size_t>{2, 4}), 2u);
  EXPECT_EQ(policy->select(std::vector<std::size_t>{0, 1, 5, 6}), 1u);
}

TEST(FixedPolicy, EdgeArms) {
  auto lowest = make_fixed_policy(4, 0);
  EXPECT_EQ(lowest->select(std::vector<std::size_t>{2, 3}), 2u);
  auto highest = make_fixed_policy(4, 3);
  EXPECT_EQ(highest->select(std::vector<std::size_t>{0, 1}), 1u);
}

TEST(FixedPolicy, RecordsRewardsForLogging) {
  auto policy = make_fixed_policy(3, 1);
  policy->update(1, 0.25);
  policy->update(0, 1.0);
  EXPECT_EQ(policy->pull_counts(), (std::vector<std::uint64_t>{1, 1, 0}));
  EXPECT_DOUBLE_EQ(policy->mean_rewards()[1], 0.25);
}

}  // namespace
}  // namespace skylink
