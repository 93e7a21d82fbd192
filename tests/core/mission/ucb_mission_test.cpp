// UCB on a mission, as the paper's Algorithm 1: each speed once (lines 3-10), then
// argmax_v mean_v + c sqrt(2 ln t / n_v) over the reachable speeds (Eq. (UCB)).
#include <gtest/gtest.h>

#include <cmath>

#include "mission_test_support.hpp"
#include "skylink/mobility/speed_profile.hpp"

namespace skylink {
namespace {

TEST(UcbMission, InitialRoundTriesTheArmsInOrder) {
  // From 1 m/s each next speed is 1 m/s up, well within a 50 m segment at 5 m/s^2, so the
  // initial round runs 0, 1, 2, ... for all 20 segments of the 30-arm set.
  const MissionRun run = test::fly(test::small_world(), "ucb", 1);
  ASSERT_EQ(run.segments.size(), 20u);
  for (std::size_t k = 0; k < run.segments.size(); ++k) {
    EXPECT_EQ(run.segments[k].arm, k) << "segment " << k;
  }
}

TEST(UcbMission, AfterTheInitialRoundPicksTheLargestIndex) {
  Scenario scenario = test::small_mission_scenario();
  scenario.uav.v_max_mps = 10.0;  // V = {1, ..., 10}: the initial round ends at segment 10
  scenario.learning.c = 0.5;
  const MissionWorld world(scenario);
  const MissionRun run = test::fly(world, "ucb", 2);
  const MissionPlan plan = world.make_mission(2).plan();
  const std::size_t arms = plan.speeds_mps.size();
  ASSERT_EQ(arms, 10u);

  std::vector<double> sum(arms, 0.0);
  std::vector<double> pulls(arms, 0.0);
  for (std::size_t k = 0; k < run.segments.size(); ++k) {
    const SegmentResult& s = run.segments[k];
    if (k < arms) {
      EXPECT_EQ(s.arm, k) << "initial round, segment " << k;
    } else {
      const double t = static_cast<double>(k + 1);
      std::size_t best = arms;
      double best_index = -INFINITY;
      for (std::size_t v :
           feasible_arms(plan.speeds_mps, s.entry_speed_mps, plan.a_max_mps2, s.distance_m)) {
        const double index =
            sum[v] / pulls[v] + scenario.learning.c * std::sqrt(2.0 * std::log(t) / pulls[v]);
        if (index > best_index) best_index = index, best = v;
      }
      EXPECT_EQ(s.arm, best) << "segment " << k;
    }
    sum[s.arm] += run.rewards[k];
    pulls[s.arm] += 1.0;
  }
}

}  // namespace
}  // namespace skylink
