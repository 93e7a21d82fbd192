// A path's link states do not depend on the speed, so replaying them (what sweeps do for
// common random numbers) flies bit for bit the same mission as the exact model.
#include <gtest/gtest.h>

#include <stdexcept>

#include "mission_test_support.hpp"
#include "skylink/mission/policy_spec.hpp"
#include "skylink/mission/replay_sampler.hpp"

namespace skylink {
namespace {

MissionRun fly_on(const MissionWorld& world, const std::string& policy, std::uint64_t seed,
                  LinkSampler& sampler) {
  Mission mission = world.make_mission(seed);
  auto p = make_policy(parse_policy_spec(policy), mission.plan().speeds_mps,
                       world.scenario().learning, seed);
  const RewardFunction reward(world.scenario().learning, mission.plan().speeds_mps, world.power());
  return run_mission(mission, *p, reward, sampler, true);
}

class ReplayEquivalence : public ::testing::TestWithParam<std::string> {};

TEST_P(ReplayEquivalence, ReplayedMissionIsBitIdenticalToTheExactOne) {
  const MissionWorld& world = test::small_world();
  for (std::uint64_t seed : {1u, 7u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    auto exact = world.make_exact_sampler();
    const MissionRun direct = fly_on(world, GetParam(), seed, *exact);

    auto source = world.make_exact_sampler();
    const std::vector<LinkState> states =
        record_path_states(world.make_mission(seed).plan(), *source);
    ReplaySampler replay(states);
    const MissionRun replayed = fly_on(world, GetParam(), seed, replay);
    test::expect_identical(direct, replayed);
  }
}

INSTANTIATE_TEST_SUITE_P(Policies, ReplayEquivalence, ::testing::Values("ucb", "random"));

TEST(ReplaySampler, RecordingSamplerKeepsWhatTheSourceSaid) {
  const MissionWorld& world = test::small_world();
  auto exact = world.make_exact_sampler();
  RecordingSampler recorder(*exact);
  const MissionPlan plan = world.make_mission(2).plan();
  const std::vector<LinkState> through_recorder = record_path_states(plan, recorder);
  auto fresh = world.make_exact_sampler();
  const std::vector<LinkState> direct = record_path_states(plan, *fresh);
  ASSERT_EQ(recorder.states().size(), direct.size());
  for (std::size_t k = 0; k < direct.size(); ++k) {
    EXPECT_EQ(recorder.states()[k].serving, direct[k].serving);
    EXPECT_EQ(recorder.states()[k].sinr_dB, direct[k].sinr_dB);
    EXPECT_EQ(recorder.states()[k].rate_bps, direct[k].rate_bps);
    EXPECT_EQ(recorder.states()[k].disconnected, direct[k].disconnected);
    EXPECT_EQ(through_recorder[k].rate_bps, direct[k].rate_bps);
  }
  // Past the recorded path, a replay refuses instead of inventing a state.
  ReplaySampler replay(direct);
  EXPECT_THROW(replay.sample(direct.size(), {0.0, 0.0, 150.0}, -1), std::out_of_range);
}

}  // namespace
}  // namespace skylink
