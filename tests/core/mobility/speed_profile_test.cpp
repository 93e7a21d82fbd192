// Tests of segment kinematics under |dV/dt| <= a_max (Sky Limits paper, Section III/IV).
#include "skylink/mobility/speed_profile.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "skylink/mobility/random.hpp"
#include "skylink/mobility/speed_set.hpp"

namespace skylink {
namespace {

TEST(Reachability, RampDistanceIsTheBoundary) {
  // 1 -> 30 m/s at 5 m/s^2 needs (30^2 - 1^2) / (2 * 5) = 899 / 10 = 89.9 m.
  EXPECT_TRUE(is_reachable(1.0, 30.0, 5.0, 89.9));
  EXPECT_TRUE(is_reachable(1.0, 30.0, 5.0, 89.9 - 5e-10));  // within the 1e-9 m slack
  EXPECT_FALSE(is_reachable(1.0, 30.0, 5.0, 89.9 - 1e-6));
  EXPECT_TRUE(is_reachable(30.0, 1.0, 5.0, 89.9));  // slowing down needs the same distance
  EXPECT_FALSE(is_reachable(30.0, 1.0, 5.0, 89.0));
  EXPECT_TRUE(is_reachable(12.0, 12.0, 5.0, 0.0));  // no ramp at all
}

TEST(SpeedProfile, DurationMatchesClosedForm) {
  // 5 -> 20 m/s at 5 m/s^2 over 100 m: ramp (400 - 25) / 10 = 37.5 m in 15 / 5 = 3 s, then
  // 62.5 m at 20 m/s = 3.125 s; total 6.125 s.
  const SpeedProfile up = SpeedProfile::make(5.0, 20.0, 5.0, 100.0);
  EXPECT_DOUBLE_EQ(up.ramp_distance_m(), 37.5);
  EXPECT_DOUBLE_EQ(up.ramp_duration_s(), 3.0);
  EXPECT_DOUBLE_EQ(up.duration_s(), 6.125);
  EXPECT_EQ(up.acceleration_mps2(), 5.0);
  // 20 -> 5: same ramp, then 62.5 m at 5 m/s = 12.5 s; total 15.5 s.
  const SpeedProfile down = SpeedProfile::make(20.0, 5.0, 5.0, 100.0);
  EXPECT_DOUBLE_EQ(down.duration_s(), 15.5);
  EXPECT_EQ(down.acceleration_mps2(), -5.0);
  // Constant speed: L / v.
  const SpeedProfile cruise = SpeedProfile::make(8.0, 8.0, 5.0, 50.0);
  EXPECT_DOUBLE_EQ(cruise.duration_s(), 6.25);
  EXPECT_EQ(cruise.ramp_duration_s(), 0.0);
}

TEST(SpeedProfile, RampUsingTheWholeSegment) {
  const SpeedProfile p = SpeedProfile::make(1.0, 30.0, 5.0, 89.9);
  EXPECT_NEAR(p.duration_s(), 29.0 / 5.0, 1e-12);
  EXPECT_NEAR(p.cruise_distance_m(), 0.0, 1e-9);
  EXPECT_NEAR(p.speed_at_distance_mps(89.9), 30.0, 1e-6);
}

TEST(SpeedProfile, RejectsUnreachableOrInvalid) {
  EXPECT_THROW(SpeedProfile::make(1.0, 30.0, 5.0, 50.0), std::invalid_argument);
  EXPECT_THROW(SpeedProfile::make(1.0, 0.0, 5.0, 50.0), std::invalid_argument);
  EXPECT_THROW(SpeedProfile::make(1.0, 2.0, 0.0, 50.0), std::invalid_argument);
  EXPECT_THROW(SpeedProfile::make(-1.0, 2.0, 5.0, 50.0), std::invalid_argument);
  EXPECT_THROW(SpeedProfile::make(1.0, 2.0, 5.0, -1.0), std::invalid_argument);
}

TEST(SpeedProfile, TimeAtDistanceAgreesWithClosedFormOnTheRamp) {
  // Slowing from 10 to 0.5 m/s at 2 m/s^2: v(s) = sqrt(100 - 4 s), t(s) = (10 - v(s)) / 2.
  const SpeedProfile p = SpeedProfile::make(10.0, 0.5, 2.0, 30.0);
  for (double s : {0.0, 1.0, 10.0, 20.0, 24.9, 24.9375}) {
    const double v = std::sqrt(100.0 - 4.0 * s);
    EXPECT_NEAR(p.speed_at_distance_mps(s), v, 1e-12) << s;
    EXPECT_NEAR(p.time_at_distance_s(s), (10.0 - v) / 2.0, 1e-12) << s;
  }
  // From hover: t(s) = sqrt(2 s / a).
  const SpeedProfile q = SpeedProfile::make(0.0, 10.0, 5.0, 30.0);
  EXPECT_EQ(q.time_at_distance_s(0.0), 0.0);
  EXPECT_NEAR(q.time_at_distance_s(2.5), 1.0, 1e-15);
}

TEST(SpeedProfile, TimeIsMonotoneAndItsDerivativeIsTheSpeed) {
  for (auto [v0, v1] : {std::pair{1.0, 30.0}, std::pair{30.0, 1.0}, std::pair{12.0, 12.0},
                        std::pair{0.0, 7.0}, std::pair{20.0, 3.0}}) {
    const SpeedProfile p = SpeedProfile::make(v0, v1, 5.0, 120.0);
    constexpr int kSteps = 12000;
    const double ds = p.length_m() / kSteps;
    double previous = p.time_at_distance_s(0.0);
    for (int i = 1; i <= kSteps; ++i) {
      const double s = i * ds;
      const double t = p.time_at_distance_s(s);
      ASSERT_GT(t, previous) << "v0=" << v0 << " v1=" << v1 << " s=" << s;
      // Under constant acceleration the mean speed ds/dt over a step equals the speed at the
      // step's middle time; only the step holding the end of the ramp deviates, by < a dt.
      const double speed = p.speed_at_time_mps(0.5 * (previous + t));
      const bool holds_ramp_end = s - ds < p.ramp_distance_m() && s > p.ramp_distance_m();
      const double tolerance = holds_ramp_end ? 5.0 * (t - previous) : 1e-7 * std::max(speed, 1.0);
      EXPECT_NEAR(ds / (t - previous), speed, tolerance)
          << "v0=" << v0 << " v1=" << v1 << " s=" << s;
      EXPECT_NEAR(p.speed_at_time_mps(t), p.speed_at_distance_mps(s), 1e-9);
      previous = t;
    }
    EXPECT_NEAR(p.time_at_distance_s(p.length_m()), p.duration_s(), 1e-12);
  }
}

TEST(SpeedProfile, AccelerationNeverExceedsTheBound) {
  Rng rng(2024);
  for (int trial = 0; trial < 2000; ++trial) {
    const double a_max = rng.uniform(0.5, 10.0);
    const double v0 = rng.uniform(0.0, 30.0);
    const double v1 = rng.uniform(0.1, 30.0);
    const double length = std::abs(v1 * v1 - v0 * v0) / (2.0 * a_max) + rng.uniform(0.0, 50.0);
    const SpeedProfile p = SpeedProfile::make(v0, v1, a_max, length);
    constexpr int kSteps = 200;
    const double dt = p.duration_s() / kSteps;
    double previous = p.speed_at_time_mps(0.0);
    EXPECT_EQ(previous, v0);
    for (int i = 1; i <= kSteps; ++i) {
      const double v = p.speed_at_time_mps(i * dt);
      ASSERT_LE(std::abs(v - previous), a_max * dt * (1.0 + 1e-9) + 1e-12) << "trial " << trial;
      ASSERT_GE(v, std::min(v0, v1) - 1e-12);
      ASSERT_LE(v, std::max(v0, v1) + 1e-12);
      previous = v;
    }
    EXPECT_EQ(previous, v1);
  }
}

TEST(SpeedProfile, EnergyIsRampPlusCruise) {
  const RotaryWingPower power{PowerConfig{}};
  // Constant speed: P(v) L / v.
  const SpeedProfile cruise = SpeedProfile::make(10.0, 10.0, 5.0, 50.0);
  EXPECT_DOUBLE_EQ(cruise.energy_J(power), power.power_W(10.0) * 5.0);
  // 5 -> 20 over 100 m: ramp of 3 s, cruise 3.125 s at 20 m/s.
  const SpeedProfile up = SpeedProfile::make(5.0, 20.0, 5.0, 100.0);
  EXPECT_DOUBLE_EQ(up.energy_J(power),
                   power.ramp_energy_J(5.0, 20.0, 3.0) + power.power_W(20.0) * 3.125);
}

TEST(FeasibleArms, SubsetOfThePaperSpeedSet) {
  const std::vector<double> speeds = make_speed_set(1.0, 30.0, 1.0);
  // From 30 m/s within 50 m at 5 m/s^2: 900 - v^2 <= 500, v >= 20 -> indices 19..29.
  std::vector<std::size_t> expected;
  for (std::size_t i = 19; i < 30; ++i) expected.push_back(i);
  EXPECT_EQ(feasible_arms(speeds, 30.0, 5.0, 50.0), expected);
  // From 1 m/s: v^2 - 1 <= 500, v <= 22.38 -> indices 0..21.
  expected.clear();
  for (std::size_t i = 0; i < 22; ++i) expected.push_back(i);
  EXPECT_EQ(feasible_arms(speeds, 1.0, 5.0, 50.0), expected);
  // A long segment allows every arm.
  EXPECT_EQ(feasible_arms(speeds, 15.0, 5.0, 1000.0).size(), 30u);
}

}  // namespace
}  // namespace skylink
