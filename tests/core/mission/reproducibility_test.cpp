// Results depend on the seeds only: not on the thread count, not on what ran before.
#include <gtest/gtest.h>

#include <algorithm>

#include "mission_test_support.hpp"
#include "skylink/mission/policy_spec.hpp"

namespace skylink {
namespace {

TEST(Reproducibility, SweepRowsAreIdenticalForAnyThreadCount) {
  SweepSpec spec;
  spec.param = "beta_h";
  spec.values = {0.0, 5.0};
  spec.runs = 6;
  spec.policies = parse_policy_list("ucb,random,thompson");
  spec.base_seed = 11;
  ASSERT_TRUE(validate_sweep(spec, Scenario{}).empty());

  std::vector<SweepResult> results;
  for (unsigned threads : {1u, 2u, 3u}) {
    spec.threads = threads;
    std::size_t calls = 0, most_done = 0;
    results.push_back(
        run_sweep(test::small_world(), spec, [&](std::size_t done, std::size_t total) {
          EXPECT_EQ(total, 6u);
          ++calls;
          most_done = std::max(most_done, done);
        }));
    EXPECT_EQ(calls, 6u);  // once per run
    EXPECT_EQ(most_done, 6u);
  }
  ASSERT_EQ(results[0].rows.size(), 2u * 4u);  // per value: the benchmark + 3 learners
  for (std::size_t t = 1; t < results.size(); ++t) {
    SCOPED_TRACE("threads " + std::to_string(t + 1));
    ASSERT_EQ(results[t].rows.size(), results[0].rows.size());
    for (std::size_t k = 0; k < results[0].rows.size(); ++k) {
      test::expect_identical(results[t].rows[k], results[0].rows[k]);
    }
  }
  // Rows come by value, benchmark first, then the learners in the order given.
  const std::vector<std::string> order{"random", "ucb", "random", "thompson"};
  for (std::size_t k = 0; k < results[0].rows.size(); ++k) {
    EXPECT_EQ(results[0].rows[k].policy, order[k % 4]);
    EXPECT_EQ(results[0].rows[k].value, spec.values[k / 4]);
  }
}

TEST(Reproducibility, SameSeedSameMission) {
  const MissionWorld& world = test::small_world();
  for (const char* policy : {"ucb", "random", "thompson"}) {
    SCOPED_TRACE(policy);
    test::expect_identical(test::fly(world, policy, 9, true), test::fly(world, policy, 9, true));
  }
}

TEST(Reproducibility, DifferentSeedsFlyDifferentPaths) {
  const MissionWorld& world = test::small_world();
  const MissionRun a = test::fly(world, "fixed:12", 1, true);
  const MissionRun b = test::fly(world, "fixed:12", 2, true);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  std::size_t differing = 0;
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    differing += (a.samples[k].x_m != b.samples[k].x_m || a.samples[k].y_m != b.samples[k].y_m);
  }
  EXPECT_GT(differing, a.samples.size() / 2) << "paths of seeds 1 and 2 should hardly meet";
  const MissionPlan pa = world.make_mission(1).plan();
  const MissionPlan pb = world.make_mission(2).plan();
  const Point2 start_a = pa.trajectory->vertices().front();
  const Point2 start_b = pb.trajectory->vertices().front();
  EXPECT_TRUE(start_a.x_m != start_b.x_m || start_a.y_m != start_b.y_m);
}

}  // namespace
}  // namespace skylink
