// What every policy must honour: feasible arms only, argument errors, statistics sizes, names,
// and reproducible randomness.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "skylink/bandit/policy_factory.hpp"
#include "synthetic_bandit.hpp"

namespace skylink {
namespace {

constexpr std::size_t kArms = 8;

struct PolicyCase {
  const char* label;
  std::string name;
  std::unique_ptr<SpeedPolicy> (*make)();
};

// Names the case in test output instead of gtest's byte dump.
void PrintTo(const PolicyCase& policy_case, std::ostream* os) {
  *os << policy_case.label;
}

std::unique_ptr<SpeedPolicy> ucb() {
  return make_ucb_policy(kArms, 1.0);
}
std::unique_ptr<SpeedPolicy> random() {
  return make_random_policy(kArms, 5);
}
std::unique_ptr<SpeedPolicy> fixed() {
  return make_fixed_policy(kArms, 4);
}
std::unique_ptr<SpeedPolicy> sw_ucb() {
  return make_sliding_window_ucb_policy(kArms, 1.0, 50);
}
std::unique_ptr<SpeedPolicy> d_ucb() {
  return make_discounted_ucb_policy(kArms, 1.0, 0.95);
}
std::unique_ptr<SpeedPolicy> thompson() {
  return make_thompson_policy(kArms, 5);
}

class EveryPolicy : public ::testing::TestWithParam<PolicyCase> {};

// Random feasible sets of two kinds: the acceleration-limited band {prev-2..prev+2} around the
// previous arm, and arbitrary non-empty subsets.
std::vector<std::size_t> random_feasible(bandit_test::TestRng& rng, std::size_t previous,
                                         bool band) {
  std::vector<std::size_t> feasible;
  if (band) {
    const std::size_t low = previous >= 2 ? previous - 2 : 0;
    const std::size_t high = std::min(kArms - 1, previous + 2);
    for (std::size_t k = low; k <= high; ++k) feasible.push_back(k);
  } else {
    for (std::size_t k = 0; k < kArms; ++k) {
      if (rng.bits() % 2 == 0) feasible.push_back(k);
    }
    if (feasible.empty()) feasible.push_back(static_cast<std::size_t>(rng.bits() % kArms));
  }
  return feasible;
}

TEST_P(EveryPolicy, SelectsOnlyFeasibleArms) {
  auto policy = GetParam().make();
  const auto bandit = bandit_test::stationary_bernoulli({0.1, 0.9, 0.2, 0.3, 0.8, 0.4, 0.95, 0.5});
  bandit_test::TestRng rng(17);
  std::size_t previous = 0;
  for (std::uint64_t t = 1; t <= 5'000; ++t) {
    const auto feasible = random_feasible(rng, previous, t % 3 != 0);
    const std::size_t arm = policy->select(feasible);
    ASSERT_TRUE(std::binary_search(feasible.begin(), feasible.end(), arm))
        << "round " << t << " arm " << arm;
    policy->update(arm, bandit.draw(rng, t, arm));
    previous = arm;
  }
}

TEST_P(EveryPolicy, HasItsName) {
  EXPECT_EQ(GetParam().make()->name(), GetParam().name);
}

TEST_P(EveryPolicy, ReportsStatisticsForEveryArm) {
  auto policy = GetParam().make();
  policy->update(2, 0.5);
  EXPECT_EQ(policy->mean_rewards().size(), kArms);
  ASSERT_EQ(policy->pull_counts().size(), kArms);
  EXPECT_EQ(policy->pull_counts()[2], 1u);
  EXPECT_DOUBLE_EQ(policy->mean_rewards()[2], 0.5);
}

// Expects std::invalid_argument whose message contains `text`.
template <typename Call>
void expect_invalid(Call call, const std::string& text) {
  try {
    call();
    ADD_FAILURE() << "no exception; expected one mentioning '" << text << "'";
  } catch (const std::invalid_argument& error) {
    EXPECT_THAT(error.what(), ::testing::HasSubstr(text));
  }
}

TEST_P(EveryPolicy, RejectsBadSelectArguments) {
  auto policy = GetParam().make();
  expect_invalid([&] { policy->select({}); }, "at least one feasible arm");
  expect_invalid([&] { policy->select(std::vector<std::size_t>{1, kArms}); }, "out of range");
  expect_invalid([&] { policy->select(std::vector<std::size_t>{3, 1}); }, "strictly ascending");
  expect_invalid([&] { policy->select(std::vector<std::size_t>{2, 2}); }, "strictly ascending");
}

TEST_P(EveryPolicy, RejectsBadUpdateArguments) {
  auto policy = GetParam().make();
  expect_invalid([&] { policy->update(kArms, 0.0); }, "arm=8 out of range");
  expect_invalid([&] { policy->update(0, std::nan("")); }, "finite");
  expect_invalid([&] { policy->update(0, std::numeric_limits<double>::infinity()); }, "finite");
  // A rejected update changes nothing.
  EXPECT_EQ(policy->pull_counts(), std::vector<std::uint64_t>(kArms, 0));
}

INSTANTIATE_TEST_SUITE_P(Policies, EveryPolicy,
                         ::testing::Values(PolicyCase{"ucb", "ucb", &ucb},
                                           PolicyCase{"random", "random", &random},
                                           PolicyCase{"fixed", "fixed", &fixed},
                                           PolicyCase{"sw_ucb", "sw-ucb", &sw_ucb},
                                           PolicyCase{"d_ucb", "d-ucb", &d_ucb},
                                           PolicyCase{"thompson", "thompson", &thompson}),
                         [](const auto& test_info) { return std::string(test_info.param.label); });

// Plays 2,000 rounds of a fixed Gaussian bandit and returns the arms.
std::vector<std::size_t> arm_sequence(SpeedPolicy& policy) {
  return bandit_test::play(policy, bandit_test::stationary_gaussian({0.1, 0.2, 0.3, 0.25}, 0.5), 4,
                           2'000, 42)
      .arms;
}

TEST(PolicyDeterminism, SameSeedSameArmsDifferentSeedDifferentArms) {
  auto random_a = make_random_policy(4, 1);
  auto random_b = make_random_policy(4, 1);
  auto random_c = make_random_policy(4, 2);
  const auto random_arms = arm_sequence(*random_a);
  EXPECT_EQ(random_arms, arm_sequence(*random_b));
  EXPECT_NE(random_arms, arm_sequence(*random_c));

  auto thompson_a = make_thompson_policy(4, 1);
  auto thompson_b = make_thompson_policy(4, 1);
  auto thompson_c = make_thompson_policy(4, 2);
  const auto thompson_arms = arm_sequence(*thompson_a);
  EXPECT_EQ(thompson_arms, arm_sequence(*thompson_b));
  EXPECT_NE(thompson_arms, arm_sequence(*thompson_c));
}

TEST(PolicyDeterminism, DeterministicPoliciesRepeatOnTheSameRewards) {
  for (auto make : {&ucb, &sw_ucb, &d_ucb}) {
    auto a = make();
    auto b = make();
    EXPECT_EQ(arm_sequence(*a), arm_sequence(*b)) << a->name();
  }
}

TEST(PolicyFactories, RejectOutOfRangeParameters) {
  expect_invalid([] { make_ucb_policy(0, 1.0); }, "arms=0");
  expect_invalid([] { make_ucb_policy(3, -0.1); }, "c=");
  expect_invalid([] { make_ucb_policy(3, std::nan("")); }, "c=");
  expect_invalid([] { make_random_policy(0, 1); }, "arms=0");
  expect_invalid([] { make_fixed_policy(0, 0); }, "arms=0");
  expect_invalid([] { make_fixed_policy(3, 3); }, "arm=3");
  expect_invalid([] { make_sliding_window_ucb_policy(3, 1.0, 0); }, "window=0");
  expect_invalid([] { make_sliding_window_ucb_policy(3, -1.0, 10); }, "c=");
  expect_invalid([] { make_discounted_ucb_policy(3, 1.0, 0.0); }, "gamma=");
  expect_invalid([] { make_discounted_ucb_policy(3, 1.0, 1.5); }, "gamma=");
  expect_invalid([] { make_discounted_ucb_policy(3, 1.0, std::nan("")); }, "gamma=");
  expect_invalid([] { make_thompson_policy(3, 1, 0.0, 0.0, 1.0); }, "prior_variance=");
  expect_invalid([] { make_thompson_policy(3, 1, 0.0, 1.0, -1.0); }, "noise_variance=");
  expect_invalid([] { make_thompson_policy(3, 1, std::nan(""), 1.0, 1.0); }, "prior_mean=");
}

}  // namespace
}  // namespace skylink
