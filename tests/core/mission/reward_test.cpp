// The reward of the paper's Eq. (reward) and the handover average of Algorithm 1, line 6,
// against values computed by hand.
#include "skylink/mission/reward.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "mission_test_support.hpp"
#include "skylink/mobility/speed_set.hpp"

namespace skylink {
namespace {

// P(V) = 100 (1 + 3 V^2 / 100^2) + 1/2 * 1 * 1 * 1 * 2 * V^3 = 100 + 0.03 V^2 + V^3 with the
// induced term off: increasing in V, so over V = {2, 4, 6, 8, 10}
//   P_min = P(2) = 100 + 0.12 + 8 = 108.12 W,  P_max = P(10) = 100 + 3 + 1000 = 1103 W.
PowerConfig cubic_power() {
  PowerConfig p;
  p.blade_profile_power_W = 100.0;
  p.induced_power_W = 0.0;
  p.tip_speed_mps = 100.0;
  p.fuselage_drag_ratio = 1.0;
  p.air_density_kg_per_m3 = 1.0;
  p.rotor_solidity = 1.0;
  p.rotor_disc_area_m2 = 2.0;
  return p;
}

LearningConfig betas() {
  LearningConfig l;
  l.beta_v = 2.0;
  l.beta_d = 3.0;
  l.beta_h = 0.5;
  l.beta_p = 1.5;
  return l;
}

SegmentResult segment(double speed_mps, double rho_d, double mean_power_W) {
  SegmentResult s;
  s.speed_mps = speed_mps;
  s.rho_d = rho_d;
  s.mean_power_W = mean_power_W;
  return s;
}

class RewardByHand : public ::testing::Test {
 protected:
  const RotaryWingPower power_{cubic_power()};
  const std::vector<double> speeds_ = make_speed_set(2.0, 10.0, 2.0);
  const RewardFunction reward_{betas(), speeds_, power_};
};

TEST_F(RewardByHand, NormalisesOverTheSpeedSet) {
  EXPECT_NEAR(reward_.p_min_W(), 108.12, 1e-12);
  EXPECT_NEAR(reward_.p_max_W(), 1103.0, 1e-12);
  EXPECT_EQ(reward_.normalised_speed(2.0), 0.0);
  EXPECT_EQ(reward_.normalised_speed(6.0), 0.5);  // (6 - 2) / (10 - 2)
  EXPECT_EQ(reward_.normalised_speed(10.0), 1.0);
  EXPECT_EQ(reward_.normalised_power(reward_.p_min_W()), 0.0);
  EXPECT_EQ(reward_.normalised_power(reward_.p_max_W()), 1.0);
}

TEST_F(RewardByHand, MatchesTheEquation) {
  // (beta_V + beta_D rho_D - beta_H nbar) (V - 2) / 8 - beta_P (P_u - 108.12) / 994.88:
  // V 6, rho 0.25, P 500, nbar 1.5: (2 + 0.75 - 0.75) 0.5 - 1.5 * 391.88 / 994.88
  EXPECT_NEAR(reward_.reward(segment(6.0, 0.25, 500.0), 1.5), 0.4091548729495015, 1e-12);
  // V 10, rho 0, P = P_max, nbar 0: 2 * 1 - 1.5 * 1 = 0.5
  EXPECT_NEAR(reward_.reward(segment(10.0, 0.0, 1103.0), 0.0), 0.5, 1e-12);
  // V = V_min: the speed term vanishes whatever rho and nbar; P = P_min: so does the cost.
  EXPECT_NEAR(reward_.reward(segment(2.0, 1.0, 108.12), 4.0), 0.0, 1e-12);
  // V 8, rho 0.5, P 300, nbar 10: (2 + 1.5 - 5) 0.75 - 1.5 * 191.88 / 994.88 (a net cost)
  EXPECT_NEAR(reward_.reward(segment(8.0, 0.5, 300.0), 10.0), -1.4143012222579607, 1e-12);
}

TEST_F(RewardByHand, HandoverFailuresAndPingPongsCostOnlyWhenWeighted) {
  SegmentResult s = segment(6.0, 0.25, 500.0);
  s.ho_failures = 2;
  s.ping_pongs = 3;
  // beta_hof = beta_pp = 0 (the default): the paper's reward, bit for bit.
  EXPECT_EQ(reward_.reward(s, 1.5), reward_.reward(segment(6.0, 0.25, 500.0), 1.5));
  LearningConfig weighted = betas();
  weighted.beta_hof = 0.25;
  weighted.beta_pp = 0.1;
  const RewardFunction r(weighted, speeds_, power_);
  // 0.4091548729495015 - 0.25 * 2 - 0.1 * 3, whatever the speed.
  EXPECT_NEAR(r.reward(s, 1.5), 0.4091548729495015 - 0.5 - 0.3, 1e-12);
  s.speed_mps = 2.0;
  s.mean_power_W = 108.12;
  EXPECT_NEAR(r.reward(s, 1.5), -0.8, 1e-12);
}

TEST(Reward, PowerExtremesAreTakenOverTheWholeSpeedSet) {
  // With the paper's power curve, P has its minimum inside [1, 30] m/s (Zeng et al. 2019,
  // Fig. 2): P_min is neither P(v_min) nor P(v_max).
  const RotaryWingPower power{PowerConfig{}};
  const std::vector<double> speeds = make_speed_set(1.0, 30.0, 1.0);
  const RewardFunction reward(LearningConfig{}, speeds, power);
  std::vector<double> p;
  for (double v : speeds) p.push_back(power.power_W(v));
  EXPECT_EQ(reward.p_min_W(), *std::min_element(p.begin(), p.end()));
  EXPECT_EQ(reward.p_max_W(), *std::max_element(p.begin(), p.end()));
  EXPECT_LT(reward.p_min_W(), p.front());
  EXPECT_LT(reward.p_min_W(), p.back());
  EXPECT_EQ(reward.p_max_W(), p.back());
}

TEST(Reward, SingleSpeedSetHasNoSpeedOrPowerTerm) {
  const RotaryWingPower power{PowerConfig{}};
  const RewardFunction reward(betas(), {5.0}, power);
  EXPECT_EQ(reward.reward(segment(5.0, 0.5, power.power_W(5.0)), 2.0), 0.0);
}

TEST(HandoverAverage, FollowsTheAlgorithm1Recursion) {
  HandoverAverage average;
  double nbar = 0.0;  // nbar_HO(0) = 0
  const std::vector<double> counts{0, 2, 1, 3, 0, 5, 1, 1};
  for (std::size_t t = 1; t <= counts.size(); ++t) {
    nbar = ((static_cast<double>(t) - 1.0) * nbar + counts[t - 1]) / static_cast<double>(t);
    EXPECT_NEAR(average.add(counts[t - 1]), nbar, 1e-14) << "t = " << t;
    EXPECT_NEAR(average.mean(), nbar, 1e-14);
  }
  EXPECT_NEAR(average.mean(), 13.0 / 8.0, 1e-14);  // the plain mean of the counts
}

TEST(HandoverAverage, RunMissionFeedsEachSegmentTheRunningAverageAndReward) {
  const MissionWorld& world = test::small_world();
  const MissionRun run = test::fly(world, "random", 6);
  const RewardFunction reward(world.scenario().learning, world.make_mission(6).plan().speeds_mps,
                              world.power());
  ASSERT_EQ(run.rewards.size(), run.segments.size());
  ASSERT_EQ(run.mean_handovers.size(), run.segments.size());
  double nbar = 0.0;
  for (std::size_t t = 1; t <= run.segments.size(); ++t) {
    const SegmentResult& s = run.segments[t - 1];
    nbar = ((static_cast<double>(t) - 1.0) * nbar + s.ho_count) / static_cast<double>(t);
    EXPECT_NEAR(run.mean_handovers[t - 1], nbar, 1e-12) << "t = " << t;
    EXPECT_EQ(run.rewards[t - 1], reward.reward(s, run.mean_handovers[t - 1])) << "t = " << t;
  }
}

}  // namespace
}  // namespace skylink
