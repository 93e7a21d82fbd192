// A segment's energy is the integral of the propulsion power over its time (paper Section
// II-C, with P(V) of Zeng, Xu, Zhang 2019, Eq. (12)), checked against a closed form.
//
// With the induced power switched off (P_i = 0) the power is a polynomial in V:
//   P(V) = P0 (1 + 3 V^2 / U^2) + K V^3,   K = 1/2 d0 rho s A.
// On a ramp V(t) = v0 + a t, t in [0, T], T = (v1 - v0) / a, dt = dV / a, so
//   E_ramp = P0 T + (P0 / U^2) (v1^3 - v0^3) / a + K (v1^4 - v0^4) / (4 a)
// (valid for a < 0 too), and the cruise at v1 over the rest of the segment,
// L - |v1^2 - v0^2| / (2 |a|), adds P(v1) (L - ramp) / v1.
#include <gtest/gtest.h>

#include <cmath>

#include "mission_test_support.hpp"
#include "skylink/mobility/speed_profile.hpp"

namespace skylink {
namespace {

PowerConfig polynomial_power() {
  PowerConfig p;  // Zeng et al. 2019 Table I, without the induced term
  p.induced_power_W = 0.0;
  return p;
}

struct ClosedForm {
  double duration_s;
  double energy_J;
};

ClosedForm closed_form(const PowerConfig& c, double v0, double v1, double a_max, double length_m) {
  const double k = 0.5 * c.fuselage_drag_ratio * c.air_density_kg_per_m3 * c.rotor_solidity *
                   c.rotor_disc_area_m2;
  const double p0 = c.blade_profile_power_W, u2 = c.tip_speed_mps * c.tip_speed_mps;
  const auto power = [&](double v) { return p0 * (1.0 + 3.0 * v * v / u2) + k * v * v * v; };
  double ramp_s = 0.0, ramp_J = 0.0, ramp_m = 0.0;
  if (v1 != v0) {
    const double a = v1 > v0 ? a_max : -a_max;
    ramp_s = (v1 - v0) / a;
    ramp_J = p0 * ramp_s + p0 / u2 * (std::pow(v1, 3) - std::pow(v0, 3)) / a +
             k * (std::pow(v1, 4) - std::pow(v0, 4)) / (4.0 * a);
    ramp_m = std::abs(v1 * v1 - v0 * v0) / (2.0 * a_max);
  }
  const double cruise_s = (length_m - ramp_m) / v1;
  return {ramp_s + cruise_s, ramp_J + power(v1) * cruise_s};
}

void expect_relative(double actual, double expected, double tolerance, const char* what) {
  EXPECT_LE(std::abs(actual - expected), tolerance * std::abs(expected))
      << what << ": " << actual << " vs closed form " << expected;
}

TEST(SegmentEnergy, SpeedProfileEnergyMatchesTheClosedFormIntegral) {
  const PowerConfig config = polynomial_power();
  const RotaryWingPower power(config);
  struct Case {
    double v0, v1, a, length;
  };
  // Up, down, from standstill, a ramp using nearly the whole segment, and no ramp at all.
  for (const Case& c : {Case{2, 12, 5, 50}, Case{12, 2, 5, 50}, Case{0, 10, 2, 40},
                        Case{1, 22, 5, 50}, Case{30, 1, 5, 89.9}, Case{3, 3, 5, 50}}) {
    SCOPED_TRACE(std::to_string(c.v0) + " -> " + std::to_string(c.v1));
    const SpeedProfile profile = SpeedProfile::make(c.v0, c.v1, c.a, c.length);
    const ClosedForm expected = closed_form(config, c.v0, c.v1, c.a, c.length);
    expect_relative(profile.duration_s(), expected.duration_s, 1e-12, "duration");
    expect_relative(profile.energy_J(power), expected.energy_J, 1e-9, "energy");
  }
}

TEST(SegmentEnergy, MissionSegmentsReportTheClosedFormEnergy) {
  Scenario scenario = test::small_mission_scenario();
  scenario.uav.power = polynomial_power();
  scenario.uav.v_min_mps = 2.0;  // V = {2, 12}: two arms
  scenario.uav.v_max_mps = 12.0;
  scenario.uav.v_step_mps = 10.0;
  const MissionWorld world(scenario);
  Mission mission = world.make_mission(3);
  ASSERT_EQ(mission.plan().speeds_mps, (std::vector<double>{2.0, 12.0}));
  auto sampler = world.make_exact_sampler();

  // Up (2 -> 12: ramp 14 m in 2 s), cruise, down, cruise, up again...
  double energy_sum_J = 0.0;
  for (std::size_t arm : {1u, 1u, 0u, 0u, 1u, 0u}) {
    const SegmentResult s = mission.fly_segment(arm, *sampler);
    SCOPED_TRACE("segment " + std::to_string(s.index));
    const ClosedForm expected = closed_form(scenario.uav.power, s.entry_speed_mps, s.speed_mps,
                                            scenario.uav.a_max_mps2, s.distance_m);
    expect_relative(s.duration_s, expected.duration_s, 1e-12, "duration");
    expect_relative(s.energy_J, expected.energy_J, 1e-9, "energy");
    expect_relative(s.mean_power_W, expected.energy_J / expected.duration_s, 1e-9, "mean power");
    energy_sum_J += s.energy_J;
  }
  EXPECT_EQ(mission.summary().energy_J, energy_sum_J);
}

}  // namespace
}  // namespace skylink
