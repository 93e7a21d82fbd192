// SW-UCB and D-UCB against plain UCB on a switching (piecewise-stationary) Bernoulli bandit,
// and on a stationary one.
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "skylink/bandit/policy_factory.hpp"
#include "synthetic_bandit.hpp"

namespace skylink {
namespace {

using bandit_test::best_arm_fraction;
using bandit_test::play;

constexpr std::uint64_t kPeriod = 2'500;
constexpr std::uint64_t kRounds = 4 * kPeriod;
constexpr double kC = 0.5;
// Garivier & Moulines (2011) tune for T rounds and Y breakpoints as tau = 2 sqrt(T ln T / Y)
// and gamma = 1 - sqrt(Y / T) / 4; for T = 1e4, Y = 3 (B = 1): tau = 350, gamma = 0.9957.
constexpr std::size_t kWindow = 350;
constexpr double kGamma = 0.9957;

// Best arm 0, then 1, 2, 0. Each switch but the last makes the old best arm bad, which plain
// UCB notices late: its many past pulls keep the old mean high.
bandit_test::SyntheticBandit switching_bandit() {
  return bandit_test::switching_bernoulli(
      {{0.8, 0.5, 0.3}, {0.2, 0.5, 0.3}, {0.2, 0.1, 0.6}, {0.7, 0.1, 0.3}}, kPeriod);
}

struct SwitchingCase {
  const char* name;
  std::unique_ptr<SpeedPolicy> (*make)();
};

// Names the case in test output instead of gtest's byte dump.
void PrintTo(const SwitchingCase& switching_case, std::ostream* os) {
  *os << switching_case.name;
}

std::unique_ptr<SpeedPolicy> make_sw() {
  return make_sliding_window_ucb_policy(3, kC, kWindow);
}
std::unique_ptr<SpeedPolicy> make_d() {
  return make_discounted_ucb_policy(3, kC, kGamma);
}

class SwitchingBandit : public ::testing::TestWithParam<SwitchingCase> {};

TEST_P(SwitchingBandit, RecoversAfterEverySwitch) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    auto policy = GetParam().make();
    const auto record = play(*policy, switching_bandit(), 3, kRounds, seed);
    for (std::uint64_t phase = 0; phase < 4; ++phase) {
      // The last 40 % of each stationary period.
      const std::uint64_t first = phase * kPeriod + kPeriod * 6 / 10 + 1;
      const std::uint64_t last = (phase + 1) * kPeriod;
      EXPECT_GT(best_arm_fraction(record, first, last), 0.7)
          << "seed=" << seed << " phase=" << phase;
    }
  }
}

TEST_P(SwitchingBandit, BeatsPlainUcb) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    auto policy = GetParam().make();
    auto ucb = make_ucb_policy(3, kC);
    const double regret = play(*policy, switching_bandit(), 3, kRounds, seed).regret.back();
    const double ucb_regret = play(*ucb, switching_bandit(), 3, kRounds, seed).regret.back();
    EXPECT_LT(regret, ucb_regret) << "seed=" << seed;
  }
}

TEST_P(SwitchingBandit, StillFindsTheBestArmWhenNothingSwitches) {
  const auto bandit = bandit_test::stationary_bernoulli({0.2, 0.5, 0.8});
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    auto policy = GetParam().make();
    const auto record = play(*policy, bandit, 3, 20'000, seed);
    EXPECT_GT(best_arm_fraction(record, 10'001, 20'000), 0.8) << "seed=" << seed;
  }
}

INSTANTIATE_TEST_SUITE_P(Policies, SwitchingBandit,
                         ::testing::Values(SwitchingCase{"sw_ucb", &make_sw},
                                           SwitchingCase{"d_ucb", &make_d}),
                         [](const auto& test_info) { return std::string(test_info.param.name); });

TEST(SwitchingBanditUcb, PlainUcbIsSlowAfterTheBestArmDrops) {
  // The premise of the comparison: in the second period plain UCB keeps playing the old best
  // arm for a large part of the period.
  auto ucb = make_ucb_policy(3, kC);
  const auto record = play(*ucb, switching_bandit(), 3, kRounds, 1);
  EXPECT_LT(best_arm_fraction(record, kPeriod + 1, 2 * kPeriod), 0.6);
}

}  // namespace
}  // namespace skylink
