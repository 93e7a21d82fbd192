// Mission::fly_segment refuses arms the UAV cannot fly and calls past the last segment, and a
// refused call leaves the mission exactly as it was.
#include <gtest/gtest.h>

#include <stdexcept>

#include "mission_test_support.hpp"

namespace skylink {
namespace {

// A sampler that counts the samples it was asked for.
class CountingSampler final : public LinkSampler {
 public:
  explicit CountingSampler(LinkSampler& inner) : inner_(inner) {}
  LinkState sample(std::size_t index, const Position3& p, std::int32_t previous) override {
    ++calls;
    return inner_.sample(index, p, previous);
  }
  std::size_t calls = 0;

 private:
  LinkSampler& inner_;
};

void expect_unchanged(const Mission& m, std::size_t next_segment, double speed_mps,
                      const MissionSummary& summary) {
  EXPECT_EQ(m.next_segment(), next_segment);
  EXPECT_EQ(m.speed_mps(), speed_mps);
  test::expect_identical(m.summary(), summary);
}

TEST(FlySegment, RejectsUnreachableAndOutOfRangeArmsWithoutSideEffects) {
  const MissionWorld& world = test::small_world();
  Mission refused = world.make_mission(4);
  Mission clean = world.make_mission(4);
  auto exact_a = world.make_exact_sampler();
  auto exact_b = world.make_exact_sampler();
  CountingSampler sampler(*exact_a);

  // From v_min = 1 m/s, 30 m/s needs (30^2 - 1^2) / (2 * 5) = 89.9 m > the 50 m segment.
  const std::size_t fastest = refused.plan().speeds_mps.size() - 1;
  ASSERT_EQ(refused.plan().speeds_mps[fastest], 30.0);
  ASSERT_EQ(refused.plan().segment_length_m(), 50.0);
  const std::vector<std::size_t> feasible_before = refused.feasible_arms();
  const MissionSummary before = refused.summary();

  EXPECT_THROW(refused.fly_segment(fastest, sampler), std::invalid_argument);
  expect_unchanged(refused, 0, 1.0, before);
  EXPECT_THROW(refused.fly_segment(fastest + 1, sampler), std::invalid_argument);
  EXPECT_THROW(refused.fly_segment(static_cast<std::size_t>(-1), sampler), std::invalid_argument);
  expect_unchanged(refused, 0, 1.0, before);
  EXPECT_EQ(refused.feasible_arms(), feasible_before);
  EXPECT_EQ(sampler.calls, 0u) << "a refused segment must not evaluate link samples";

  // The mission then flies exactly as one that never saw the refused calls.
  for (std::size_t arm : {5u, 9u, 3u}) {
    test::expect_identical(refused.fly_segment(arm, sampler), clean.fly_segment(arm, *exact_b));
  }
  // From 4 m/s (arm 3), 30 m/s is still out of reach: (900 - 16) / 10 = 88.4 m > 50 m.
  const MissionSummary mid = refused.summary();
  EXPECT_THROW(refused.fly_segment(fastest, sampler), std::invalid_argument);
  expect_unchanged(refused, 3, 4.0, mid);
  test::expect_identical(refused.fly_segment(4, sampler), clean.fly_segment(4, *exact_b));
}

TEST(FlySegment, RejectsACallAfterTheLastSegment) {
  const MissionWorld& world = test::small_world();
  Mission mission = world.make_mission(5);
  auto sampler = world.make_exact_sampler();
  while (!mission.done()) mission.fly_segment(mission.feasible_arms().front(), *sampler);
  ASSERT_EQ(mission.next_segment(), 20u);
  EXPECT_TRUE(mission.feasible_arms().empty());
  const MissionSummary after = mission.summary();
  const double speed_mps = mission.speed_mps();
  EXPECT_THROW(mission.fly_segment(0, *sampler), std::invalid_argument);
  expect_unchanged(mission, 20, speed_mps, after);
}

}  // namespace
}  // namespace skylink
