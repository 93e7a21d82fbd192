// SegmentLearner: the step API of Algorithm 1. The summary it sums equals Mission::summary() bit
// for bit, a learner fed segments that travelled as values (as over DDS) learns what
// run_mission learns, and a refused step changes nothing.
#include "skylink/mission/segment_learner.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "mission_test_support.hpp"
#include "skylink/mission/policy_spec.hpp"

namespace skylink {
namespace {

struct Flight {
  Mission mission;
  std::unique_ptr<SpeedPolicy> policy;
  RewardFunction reward;
};

Flight start(const std::string& policy, std::uint64_t seed) {
  const MissionWorld& world = test::small_world();
  Mission mission = world.make_mission(seed);
  auto p = make_policy(parse_policy_spec(policy), mission.plan().speeds_mps,
                       world.scenario().learning, seed);
  RewardFunction reward(world.scenario().learning, mission.plan().speeds_mps, world.power());
  return {std::move(mission), std::move(p), reward};
}

TEST(SegmentLearner, SummaryEqualsTheMissionsOwnBitForBit) {
  for (const char* policy : {"ucb", "random", "fixed:12"}) {
    SCOPED_TRACE(policy);
    Flight f = start(policy, 7);
    auto sampler = test::small_world().make_exact_sampler();
    SegmentLearner learner(*f.policy, f.reward, policy, 7, f.mission.plan().segments);
    while (!f.mission.done()) {
      learner.observe(f.mission.fly_segment(learner.select(f.mission.feasible_arms()), *sampler));
    }
    test::expect_identical(learner.summary(), f.mission.summary());
    test::expect_identical(learner.run().summary, f.mission.summary());
    EXPECT_EQ(learner.next_start_time_s(), f.mission.summary().travel_time_s);
    EXPECT_EQ(learner.run().policy, policy);
    EXPECT_EQ(learner.run().seed, 7u);
  }
}

TEST(SegmentLearner, SegmentsThatTravelledAsValuesLearnWhatRunMissionLearns) {
  const MissionRun ref = test::fly(test::small_world(), "ucb", 3);
  Flight f = start("ucb", 3);
  auto sampler = test::small_world().make_exact_sampler();
  SegmentLearner learner(*f.policy, f.reward, "ucb", 3);
  while (!f.mission.done()) {
    const std::size_t arm = learner.select(f.mission.feasible_arms());
    // What an agent rebuilds from a LinkKpi: the fields the reward reads, nothing else.
    const SegmentResult flown = f.mission.fly_segment(arm, *sampler);
    SegmentResult seen;
    seen.index = flown.index;
    seen.arm = arm;
    seen.speed_mps = flown.speed_mps;
    seen.duration_s = flown.duration_s;
    seen.mean_power_W = flown.mean_power_W;
    seen.rho_d = flown.rho_d;
    seen.ho_count = flown.ho_count;
    seen.ho_total = flown.ho_total;
    learner.observe(seen);
  }
  const MissionRun& run = learner.run();
  ASSERT_EQ(run.segments.size(), ref.segments.size());
  for (std::size_t k = 0; k < ref.segments.size(); ++k) {
    SCOPED_TRACE("segment " + std::to_string(k));
    EXPECT_EQ(run.segments[k].arm, ref.segments[k].arm);
    EXPECT_EQ(run.rewards[k], ref.rewards[k]);
    EXPECT_EQ(run.mean_handovers[k], ref.mean_handovers[k]);
  }
  EXPECT_EQ(run.summary.handovers, ref.summary.handovers);
}

TEST(SegmentLearner, ObserveWithoutSelectIsALogicError) {
  Flight f = start("ucb", 1);
  SegmentLearner learner(*f.policy, f.reward, "ucb", 1);
  EXPECT_FALSE(learner.awaiting_segment());
  EXPECT_THROW(learner.observe(SegmentResult{}), std::logic_error);
  EXPECT_TRUE(learner.run().segments.empty());
}

TEST(SegmentLearner, ARefusedSegmentChangesNothing) {
  Flight f = start("ucb", 1);
  auto sampler = test::small_world().make_exact_sampler();
  SegmentLearner learner(*f.policy, f.reward, "ucb", 1);
  const std::size_t arm = learner.select(f.mission.feasible_arms());
  SegmentResult segment = f.mission.fly_segment(arm, *sampler);

  SegmentResult wrong_arm = segment;
  wrong_arm.arm = arm + 1;
  EXPECT_THROW(learner.observe(wrong_arm), std::invalid_argument);
  SegmentResult not_finite = segment;
  not_finite.mean_power_W = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(learner.observe(not_finite), std::invalid_argument);
  EXPECT_TRUE(learner.awaiting_segment());
  EXPECT_TRUE(learner.run().segments.empty());
  EXPECT_EQ(learner.next_start_time_s(), 0.0);

  // The genuine segment still goes in, with nbar_H as if nothing had been refused.
  learner.observe(segment);
  ASSERT_EQ(learner.run().mean_handovers.size(), 1u);
  EXPECT_EQ(learner.run().mean_handovers[0], static_cast<double>(segment.ho_count));
  EXPECT_FALSE(learner.awaiting_segment());
}

}  // namespace
}  // namespace skylink
