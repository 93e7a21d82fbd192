// The acceleration bound |dV/dt| <= a_max of the paper's problem (Eq. constraint_acceleration)
// holds in every recorded trace, for every policy, and every chosen speed was offered as
// reachable (the subset V~ of Eq. (UCB)).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "mission_test_support.hpp"
#include "skylink/mission/policy_spec.hpp"
#include "skylink/mobility/speed_profile.hpp"

namespace skylink {
namespace {

class AccelerationConstraint : public ::testing::TestWithParam<std::string> {};

TEST_P(AccelerationConstraint, HoldsBetweenEverySampleAndEveryArmWasFeasible) {
  const MissionWorld& world = test::small_world();
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    Mission mission = world.make_mission(seed);
    const MissionPlan& plan = mission.plan();
    test::RecordingPolicy policy(make_policy(parse_policy_spec(GetParam()), plan.speeds_mps,
                                             world.scenario().learning, seed));
    const RewardFunction reward(world.scenario().learning, plan.speeds_mps, world.power());
    auto sampler = world.make_exact_sampler();
    const MissionRun run = run_mission(mission, policy, reward, *sampler, true);

    ASSERT_EQ(run.segments.size(), plan.segments);
    ASSERT_EQ(policy.offered().size(), plan.segments);
    double speed_before_mps = plan.initial_speed_mps;
    for (std::size_t k = 0; k < run.segments.size(); ++k) {
      const SegmentResult& s = run.segments[k];
      // The speed is continuous across segment borders: each ramp starts where the last ended.
      EXPECT_EQ(s.entry_speed_mps, speed_before_mps) << "segment " << k;
      // What the policy was offered is the set of speeds reachable from the entry speed
      // within the segment, recomputed here independently of the mission.
      const std::vector<std::size_t> reachable =
          feasible_arms(plan.speeds_mps, s.entry_speed_mps, plan.a_max_mps2, s.distance_m);
      EXPECT_EQ(policy.offered()[k], reachable) << "segment " << k;
      EXPECT_EQ(policy.chosen()[k], s.arm);
      EXPECT_NE(std::find(reachable.begin(), reachable.end(), s.arm), reachable.end())
          << "segment " << k << " flew arm " << s.arm;
      EXPECT_EQ(s.speed_mps, plan.speeds_mps[s.arm]);
      // The ramp fits: |v1^2 - v0^2| / (2 a_max) <= L.
      EXPECT_LE(std::abs(s.speed_mps * s.speed_mps - s.entry_speed_mps * s.entry_speed_mps) /
                    (2.0 * plan.a_max_mps2),
                s.distance_m + 1e-9);
      speed_before_mps = s.speed_mps;
    }

    ASSERT_GT(run.samples.size(), 100u);
    for (std::size_t k = 0; k + 1 < run.samples.size(); ++k) {
      const SampleRecord& a = run.samples[k];
      const SampleRecord& b = run.samples[k + 1];
      ASSERT_GT(b.t_s, a.t_s) << "sample " << k;
      const double accel_mps2 = (b.speed_mps - a.speed_mps) / (b.t_s - a.t_s);
      EXPECT_LE(std::abs(accel_mps2), plan.a_max_mps2 + 1e-9)
          << "samples " << k << ", " << k + 1 << ": v " << a.speed_mps << " -> " << b.speed_mps
          << " in " << b.t_s - a.t_s << " s";
      EXPECT_GE(a.speed_mps, plan.speeds_mps.front() - 1e-12);
      EXPECT_LE(a.speed_mps, plan.speeds_mps.back() + 1e-12);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(EveryPolicy, AccelerationConstraint,
                         ::testing::Values("ucb", "random", "fixed:12", "swucb", "ducb",
                                           "thompson"),
                         [](const auto& test_info) {
                           std::string name = test_info.param;
                           for (char& c : name) {
                             if (c == ':') c = '_';
                           }
                           return name;
                         });

}  // namespace
}  // namespace skylink
