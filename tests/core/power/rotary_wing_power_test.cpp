// Tests of the rotary-wing propulsion power of Zeng, Xu, Zhang, IEEE TWC 2019, Eq. (12).
#include "skylink/power/rotary_wing_power.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace skylink {
namespace {

// Eq. (12) in long double with the plain difference form sqrt(1 + x^2) - x: an independent
// reference for moderate speeds, where 64 mantissa bits absorb the cancellation.
long double reference_power_W(const PowerConfig& c, long double v) {
  const long double v0 = c.induced_velocity_mps;
  const long double tip = c.tip_speed_mps;
  const long double x = v * v / (2.0L * v0 * v0);
  const long double k = 0.5L * c.fuselage_drag_ratio * c.air_density_kg_per_m3 * c.rotor_solidity *
                        c.rotor_disc_area_m2;
  return c.blade_profile_power_W * (1.0L + 3.0L * v * v / (tip * tip)) +
         c.induced_power_W * std::sqrt(std::sqrt(1.0L + x * x) - x) + k * v * v * v;
}

// The form printed in the Sky Limits paper, with v0^2 instead of v0^4 inside the root.
double typo_power_W(const PowerConfig& c, double v) {
  const double v0 = c.induced_velocity_mps;
  const double tip = c.tip_speed_mps;
  const double k = 0.5 * c.fuselage_drag_ratio * c.air_density_kg_per_m3 * c.rotor_solidity *
                   c.rotor_disc_area_m2;
  return c.blade_profile_power_W * (1.0 + 3.0 * v * v / (tip * tip)) +
         c.induced_power_W *
             std::sqrt(std::sqrt(1.0 + v * v * v * v / (4.0 * v0 * v0)) - v * v / (2.0 * v0 * v0)) +
         k * v * v * v;
}

PowerConfig induced_only() {
  PowerConfig c;
  c.blade_profile_power_W = 0.0;
  c.fuselage_drag_ratio = 0.0;
  return c;
}

TEST(RotaryWingPower, HoverPowerIsBladePlusInduced) {
  const RotaryWingPower power{PowerConfig{}};
  // P0 + Pi = 79.856 + 88.628 = 168.484 W (Zeng et al. Table I).
  EXPECT_DOUBLE_EQ(power.hover_power_W(), 168.484);
  EXPECT_NEAR(power.power_W(0.0), 168.484, 1e-12);
}

// Hand arithmetic with the defaults: U_tip = 120, v0 = 4.03 (2 v0^2 = 32.4818), and
// K = 0.5 * 0.6 * 1.225 * 0.05 * 0.503 = 0.009242625.
TEST(RotaryWingPower, MatchesHandComputedValues) {
  const RotaryWingPower power{PowerConfig{}};
  // V = 5:  blade 79.856 (1 + 75/14400) = 80.271917; x = 25/32.4818 = 0.769662,
  //         sqrt(1 + x^2) = 1.261895, difference 0.492233, root 0.701593, * 88.628 = 62.180821;
  //         drag 0.009242625 * 125 = 1.155328.  Sum 143.608066 W.
  EXPECT_NEAR(power.power_W(5.0), 143.608066, 1e-5);
  // V = 10: blade 79.856 (1 + 300/14400) = 81.519667; x = 100/32.4818 = 3.078647,
  //         sqrt(1 + x^2) = 3.236984, difference 0.158337, root 0.397916, * 88.628 = 35.266516;
  //         drag 0.009242625 * 1000 = 9.242625.  Sum 126.028808 W.
  EXPECT_NEAR(power.power_W(10.0), 126.028808, 1e-5);
  // V = 20: blade 79.856 (1 + 1200/14400) = 86.510667; x = 400/32.4818 = 12.314588,
  //         sqrt(1 + x^2) = 12.355124, difference 0.040536, root 0.201334, * 88.628 = 17.843864;
  //         drag 0.009242625 * 8000 = 73.941.  Sum 178.295531 W.
  EXPECT_NEAR(power.power_W(20.0), 178.295531, 1e-5);
}

TEST(RotaryWingPower, DiffersFromThePapersTypo) {
  const PowerConfig config;
  const RotaryWingPower power{config};
  // With v0^2 in the root the V = 10 value is 362.04 W instead of 126.03 W: the hand-computed
  // check above would fail for the typo form by far more than its 1e-5 W tolerance.
  EXPECT_NEAR(typo_power_W(config, 10.0), 362.035437, 1e-5);
  EXPECT_GT(std::abs(typo_power_W(config, 10.0) - 126.028808), 200.0);
  for (double v : {5.0, 10.0, 20.0}) {
    EXPECT_GT(std::abs(power.power_W(v) - typo_power_W(config, v)), 50.0) << "v=" << v;
  }
}

TEST(RotaryWingPower, MatchesLongDoubleReferenceOverTheFlightEnvelope) {
  const PowerConfig config;
  const RotaryWingPower power{config};
  for (int i = 0; i <= 3000; ++i) {
    const double v = 0.1 * i;  // 0 .. 300 m/s
    const double reference = static_cast<double>(reference_power_W(config, v));
    EXPECT_NEAR(power.power_W(v), reference, 1e-14 * reference) << "v=" << v;
  }
}

// For large x, sqrt(1 + x^2) - x = 1/(2x) - 1/(8 x^3) + ..., so the induced factor is
// (2x)^(-1/2) (1 - 1/(4 x^2))^(1/2) = (2x)^(-1/2) (1 - 1/(8 x^2)) up to O(x^-4).
TEST(RotaryWingPower, InducedTermHasNoCancellationAtHighSpeed) {
  const PowerConfig config = induced_only();
  const RotaryWingPower power{config};
  const long double v0 = config.induced_velocity_mps;
  for (double v : {1e3, 1e4, 1e5, 1e6}) {
    const long double x = static_cast<long double>(v) * v / (2.0L * v0 * v0);
    const long double asymptote =
        config.induced_power_W / std::sqrt(2.0L * x) * (1.0L - 1.0L / (8.0L * x * x));
    const double expected = static_cast<double>(asymptote);
    EXPECT_NEAR(power.power_W(v), expected, 1e-14 * expected) << "v=" << v;
  }
  // The naive double form is off by ~1e-3 relative at 1e4 m/s: the check above discriminates.
  const double x = 1e8 / (2.0 * 4.03 * 4.03);
  const double naive = config.induced_power_W * std::sqrt(std::sqrt(1.0 + x * x) - x);
  EXPECT_GT(std::abs(naive - power.power_W(1e4)), 1e-9 * power.power_W(1e4));
}

TEST(RotaryWingPower, EnergyPerMetreIsPowerOverSpeed) {
  const RotaryWingPower power{PowerConfig{}};
  EXPECT_EQ(power.energy_per_m_J(0.0), std::numeric_limits<double>::infinity());
  EXPECT_DOUBLE_EQ(power.energy_per_m_J(10.0), power.power_W(10.0) / 10.0);
}

// Brute-force argmin of an objective on a 1e-5 grid in long double, refined by the vertex of
// the parabola through the best grid point and its neighbours (error ~h^2, far below 1e-6).
template <typename Objective>
double brute_force_argmin(Objective objective, double lo, double hi) {
  constexpr double h = 1e-5;
  const long n = std::lround((hi - lo) / h);
  long best = 0;
  long double best_value = objective(lo);
  for (long k = 1; k <= n; ++k) {
    const long double value = objective(lo + static_cast<long double>(k) * h);
    if (value < best_value) {
      best_value = value;
      best = k;
    }
  }
  if (best == 0 || best == n) return lo + static_cast<double>(best) * h;
  const long double x = lo + static_cast<long double>(best) * h;
  const long double left = objective(x - h);
  const long double right = objective(x + h);
  return static_cast<double>(x - 0.5L * h * (right - left) / (right - 2.0L * best_value + left));
}

TEST(RotaryWingPower, MinimumPowerSpeedOfTheDefaultUav) {
  const PowerConfig config;
  const RotaryWingPower power{config};
  const double v_me = power.min_power_speed_mps(1.0, 30.0);
  const double scan =
      brute_force_argmin([&](long double v) { return reference_power_W(config, v); }, 1.0, 30.0);
  EXPECT_NEAR(v_me, scan, 1e-6);
  // Root of dP/dV found with mpmath at 40 digits: 10.2124767713426664 m/s, P = 126.00245 W.
  EXPECT_NEAR(v_me, 10.2124767713426664, 1e-9);
  EXPECT_NEAR(power.power_W(v_me), 126.0024543639756, 1e-9);
}

TEST(RotaryWingPower, MaximumRangeSpeedOfTheDefaultUav) {
  const PowerConfig config;
  const RotaryWingPower power{config};
  const double v_mr = power.max_range_speed_mps(1.0, 30.0);
  const double scan = brute_force_argmin(
      [&](long double v) { return reference_power_W(config, v) / v; }, 1.0, 30.0);
  EXPECT_NEAR(v_mr, scan, 1e-6);
  // Root of d(P/V)/dV found with mpmath at 40 digits: 18.2951215103120053 m/s, 8.8287 J/m.
  EXPECT_NEAR(v_mr, 18.2951215103120053, 1e-9);
  EXPECT_NEAR(power.energy_per_m_J(v_mr), 8.828711547877046, 1e-12);
  // From 0 the search starts at a tiny positive speed and finds the same point.
  EXPECT_NEAR(power.max_range_speed_mps(0.0, 30.0), v_mr, 1e-9);
}

TEST(RotaryWingPower, OptimalSpeedsAtTheRangeEnds) {
  const RotaryWingPower power{PowerConfig{}};
  // P increases past V_me = 10.21 and decreases before it; P/V increases past V_mr = 18.30.
  EXPECT_EQ(power.min_power_speed_mps(12.0, 30.0), 12.0);
  EXPECT_EQ(power.min_power_speed_mps(1.0, 8.0), 8.0);
  EXPECT_EQ(power.max_range_speed_mps(20.0, 30.0), 20.0);
  EXPECT_EQ(power.max_range_speed_mps(1.0, 15.0), 15.0);
  EXPECT_EQ(power.min_power_speed_mps(7.0, 7.0), 7.0);
  EXPECT_THROW((void)power.min_power_speed_mps(30.0, 1.0), std::invalid_argument);
  EXPECT_THROW((void)power.max_range_speed_mps(-1.0, 1.0), std::invalid_argument);
}

TEST(RotaryWingPower, RampEnergyMatchesClosedFormWithoutInducedPower) {
  PowerConfig config;
  config.induced_power_W = 0.0;
  const RotaryWingPower power{config};
  // P(v) = P0 + (3 P0 / U^2) v^2 + K v^3, and with v linear in t over duration T,
  // E = T / (v1 - v0) * [P0 (v1 - v0) + P0 / U^2 (v1^3 - v0^3) + K / 4 (v1^4 - v0^4)].
  const double p0 = config.blade_profile_power_W;
  const double u2 = config.tip_speed_mps * config.tip_speed_mps;
  const double k = 0.5 * 0.6 * 1.225 * 0.05 * 0.503;
  auto closed_form = [&](double v0, double v1, double t) {
    return t / (v1 - v0) *
           (p0 * (v1 - v0) + p0 / u2 * (v1 * v1 * v1 - v0 * v0 * v0) +
            k / 4.0 * (v1 * v1 * v1 * v1 - v0 * v0 * v0 * v0));
  };
  for (auto [v0, v1, t] : {std::array{1.0, 30.0, 5.8}, std::array{30.0, 1.0, 5.8},
                           std::array{0.0, 12.0, 2.4}, std::array{17.0, 18.0, 0.2}}) {
    const double expected = closed_form(v0, v1, t);
    EXPECT_NEAR(power.ramp_energy_J(v0, v1, t), expected, 1e-9 * expected) << v0 << " -> " << v1;
  }
}

TEST(RotaryWingPower, RampEnergyOfTheFullModel) {
  const PowerConfig config;
  const RotaryWingPower power{config};
  // mpmath quad at 40 digits of P(3 + 22 t / 4.4) over t in [0, 4.4]: 689.17264225153191 J.
  EXPECT_NEAR(power.ramp_energy_J(3.0, 25.0, 4.4), 689.17264225153191, 1e-12 * 689.17);
  // The energy depends only on the speeds swept, so slowing down costs the same.
  EXPECT_NEAR(power.ramp_energy_J(25.0, 3.0, 4.4), 689.17264225153191, 1e-12 * 689.17);
  // A ramp from hover: composite Simpson in long double on 200000 intervals as reference.
  const long double duration = 6.0L;
  const int n = 200000;
  long double sum = 0.0L;
  for (int i = 0; i <= n; ++i) {
    const long double t = duration * i / n;
    const long double weight = (i == 0 || i == n) ? 1.0L : (i % 2 == 1 ? 4.0L : 2.0L);
    sum += weight * reference_power_W(config, 30.0L * t / duration);
  }
  const double simpson = static_cast<double>(sum * duration / (3.0L * n));
  EXPECT_NEAR(power.ramp_energy_J(0.0, 30.0, 6.0), simpson, 1e-12 * simpson);
}

TEST(RotaryWingPower, RampEnergyEdgeCases) {
  const RotaryWingPower power{PowerConfig{}};
  EXPECT_EQ(power.ramp_energy_J(5.0, 20.0, 0.0), 0.0);
  EXPECT_EQ(power.ramp_energy_J(12.0, 12.0, 3.5), power.power_W(12.0) * 3.5);
  EXPECT_THROW((void)power.ramp_energy_J(5.0, 20.0, -1.0), std::invalid_argument);
  EXPECT_THROW((void)power.ramp_energy_J(-5.0, 20.0, 1.0), std::invalid_argument);
}

TEST(RotaryWingPower, RejectsUnusableParameters) {
  PowerConfig config;
  config.tip_speed_mps = 0.0;
  EXPECT_THROW(RotaryWingPower{config}, std::invalid_argument);
  config = PowerConfig{};
  config.induced_velocity_mps = -4.0;
  EXPECT_THROW(RotaryWingPower{config}, std::invalid_argument);
  config = PowerConfig{};
  config.blade_profile_power_W = std::nan("");
  EXPECT_THROW(RotaryWingPower{config}, std::invalid_argument);
}

}  // namespace
}  // namespace skylink
