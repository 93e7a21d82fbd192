// The paper's overall objective (Section V)
//   f = a1 T/T^B + a2 P/P^B + a3 T_D/T_D^B + a4 R_H/R_H^B,  a_i >= 0, sum a_i = 1,
// which "is equal to 1 for the benchmark".
#include "skylink/mission/objective.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <limits>

#include "mission_test_support.hpp"
#include "skylink/mission/policy_spec.hpp"

namespace skylink {
namespace {

IndicatorMeans means(double t, double p, double td, double rh) {
  return {t, p, td, rh};
}

TEST(Objective, BenchmarkAgainstItselfIsExactlyOne) {
  const IndicatorMeans b = means(812.5, 171.3, 42.25, 0.0173);
  const IndicatorMeans never_disconnected = means(812.5, 171.3, 0.0, 0.0173);
  // Weight vectors that satisfy the paper's sum a_i = 1, as the CLI accepts them.
  for (const std::array<double, 4>& w : {std::array<double, 4>{0.25, 0.25, 0.25, 0.25},
                                         {1.0, 0.0, 0.0, 0.0},
                                         {0.0, 0.0, 0.0, 1.0},
                                         {0.5, 0.5, 0.0, 0.0},
                                         {0.1, 0.2, 0.3, 0.4},
                                         {0.4, 0.3, 0.2, 0.1},
                                         {0.7, 0.1, 0.1, 0.1}}) {
    SCOPED_TRACE(::testing::PrintToString(w));
    EXPECT_EQ(objective_f(b, b, w), 1.0) << std::setprecision(17) << objective_f(b, b, w);
    // 0/0 counts as 1.
    EXPECT_EQ(objective_f(never_disconnected, never_disconnected, w), 1.0)
        << std::setprecision(17) << objective_f(never_disconnected, never_disconnected, w);
  }
}

TEST(Objective, RatioRules) {
  EXPECT_EQ(indicator_ratio(3.0, 4.0), 0.75);
  EXPECT_EQ(indicator_ratio(0.0, 0.0), 1.0);  // neither disconnects: as good as the benchmark
  EXPECT_EQ(indicator_ratio(0.0, 2.0), 0.0);
  EXPECT_EQ(indicator_ratio(1.0, 0.0), std::numeric_limits<double>::infinity());
}

TEST(Objective, WeightedSumByHand) {
  // T 0.5 T^B, P 1.2 P^B, T_D 0.25 T_D^B, R_H 0.4 R_H^B with a = (0.25, 0.25, 0.25, 0.25):
  // 0.25 (0.5 + 1.2 + 0.25 + 0.4) = 0.5875.
  const IndicatorMeans b = means(1000.0, 200.0, 40.0, 0.05);
  const IndicatorMeans p = means(500.0, 240.0, 10.0, 0.02);
  EXPECT_NEAR(objective_f(p, b, {0.25, 0.25, 0.25, 0.25}), 0.5875, 1e-15);
  // a = (0, 1, 0, 0): power alone.
  EXPECT_NEAR(objective_f(p, b, {0.0, 1.0, 0.0, 0.0}), 1.2, 1e-15);
}

TEST(Objective, ZeroWeightDropsAnInfiniteRatio) {
  // The benchmark never disconnects, the policy does: T_D / T_D^B = +inf.
  const IndicatorMeans b = means(1000.0, 200.0, 0.0, 0.05);
  const IndicatorMeans p = means(800.0, 200.0, 5.0, 0.05);
  EXPECT_TRUE(std::isinf(objective_f(p, b, {0.25, 0.25, 0.25, 0.25})));
  // With a3 = 0 the disconnection is ignored (paper Section III: "the disconnectivity weight
  // ... is set to zero"): 0.5 * 0.8 + 0.5 * 1 = 0.9, not 0 * inf = NaN.
  EXPECT_NEAR(objective_f(p, b, {0.5, 0.0, 0.0, 0.5}), 0.9, 1e-15);
}

TEST(Objective, MeanIndicatorsAverageEachField) {
  MissionSummary a, b;
  a.travel_time_s = 100.0, a.mean_power_W = 150.0, a.disconnected_s = 0.0, a.ho_rate_per_s = 0.02;
  b.travel_time_s = 300.0, b.mean_power_W = 250.0, b.disconnected_s = 10.0, b.ho_rate_per_s = 0.04;
  const IndicatorMeans m = mean_indicators({a, b});
  EXPECT_EQ(m.travel_time_s, 200.0);
  EXPECT_EQ(m.mean_power_W, 200.0);
  EXPECT_EQ(m.disconnected_s, 5.0);
  EXPECT_NEAR(m.ho_rate_per_s, 0.03, 1e-15);
  const IndicatorMeans none = mean_indicators({});
  EXPECT_EQ(none.travel_time_s, 0.0);
}

TEST(Objective, SweepBenchmarkRowsHaveFExactlyOne) {
  SweepSpec spec;
  spec.param = "beta_v";
  spec.values = {0.5, 2.0};
  spec.runs = 4;
  spec.policies = parse_policy_list("ucb,random");
  const SweepResult result = run_sweep(test::small_world(), spec);
  ASSERT_EQ(result.rows.size(), 6u);  // per value: the benchmark, ucb, random
  std::size_t random_rows = 0;
  for (const SweepRow& row : result.rows) {
    if (row.policy != "random") continue;
    ++random_rows;
    EXPECT_EQ(row.f, 1.0) << "value " << row.value;
    // The paired bootstrap resamples both sides alike, so its interval collapses on 1 too.
    EXPECT_EQ(row.f_lo, 1.0);
    EXPECT_EQ(row.f_hi, 1.0);
  }
  // The benchmark row and the learner "random" row of each value: the same seeds, the same
  // policy stream, so the same flights.
  EXPECT_EQ(random_rows, 4u);
}

}  // namespace
}  // namespace skylink
