// A sweep over a scenario parameter: each value is its own scenario with its own benchmark,
// and equals a sweep of that scenario alone.
#include <gtest/gtest.h>

#include "skylink/mission/sweep.hpp"

namespace skylink {
namespace {

Scenario small_scenario(const std::string& model) {
  Scenario s;
  s.network.area_m = {2000.0, 2000.0};
  s.mission.path_length_m = 1500.0;
  s.mission.segments = 30;
  s.mission.leg_length_m = 500.0;
  s.radio_map.enabled = false;  // the exact model: no map to build
  s.link.handover.model = model;
  return s;
}

SweepSpec spec_of(const std::string& param, std::vector<double> values) {
  SweepSpec spec;
  spec.param = param;
  spec.values = std::move(values);
  spec.runs = 2;
  spec.policies = parse_policy_list("ucb");
  spec.base_seed = 3;
  spec.threads = 2;
  return spec;
}

void expect_same_summary(const MissionSummary& a, const MissionSummary& b) {
  EXPECT_EQ(a.travel_time_s, b.travel_time_s);
  EXPECT_EQ(a.disconnected_s, b.disconnected_s);
  EXPECT_EQ(a.handovers, b.handovers);
  EXPECT_EQ(a.ho_failures, b.ho_failures);
  EXPECT_EQ(a.rlfs, b.rlfs);
  EXPECT_EQ(a.ping_pongs, b.ping_pongs);
  EXPECT_EQ(a.interruption_s, b.interruption_s);
}

// Every run of value v of `swept` equals the run of a one-value learning sweep (beta_v at
// its default) of the scenario with that value set.
void expect_each_value_is_its_own_scenario(const std::string& model, const std::string& param,
                                           const std::vector<double>& values) {
  const Scenario base = small_scenario(model);
  const SweepSpec spec = spec_of(param, values);
  ASSERT_TRUE(validate_sweep(spec, base).empty());
  const SweepResult swept = run_sweep(MissionWorld(base), spec);
  ASSERT_EQ(swept.rows.size(), values.size() * 2);
  ASSERT_EQ(swept.runs.size(), values.size() * 2 * spec.runs);
  for (std::size_t v = 0; v < values.size(); ++v) {
    SCOPED_TRACE(param + " = " + std::to_string(values[v]));
    Scenario alone = base;
    set_scenario_param(alone, param, values[v]);
    const SweepResult single = run_sweep(MissionWorld(alone), spec_of("beta_v", {1.0}));
    ASSERT_EQ(single.runs.size(), 2 * spec.runs);
    for (std::size_t k = 0; k < single.runs.size(); ++k) {
      const SweepRun& a = swept.runs[v * single.runs.size() + k];
      const SweepRun& b = single.runs[k];
      EXPECT_EQ(a.policy, b.policy);
      EXPECT_EQ(a.value, values[v]);
      expect_same_summary(a.summary, b.summary);
    }
  }
  // The values are different scenarios: their benchmarks differ.
  EXPECT_NE(swept.runs[0].summary.disconnected_s, swept.runs[2 * spec.runs].summary.disconnected_s);
}

TEST(SweepScenarioParam, AltitudeValuesAreTheirOwnScenarios) {
  expect_each_value_is_its_own_scenario("ideal", "uav.altitude_m", {120.0, 250.0});
}

TEST(SweepScenarioParam, TimeToTriggerValuesUnderA3AreTheirOwnScenarios) {
  expect_each_value_is_its_own_scenario("a3", "link.handover.time_to_trigger_s", {0.04, 1.024});
}

TEST(SweepScenarioParam, ValuesAreCheckedAsTheirKey) {
  const Scenario base = small_scenario("a3");
  const FieldErrors errors =
      validate_sweep(spec_of("link.handover.a3_offset_dB", {1.0, 16.0}), base);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].field, "--values (link.handover.a3_offset_dB)");
  EXPECT_EQ(errors[0].value, "16");
}

}  // namespace
}  // namespace skylink

namespace skylink {
namespace {

TEST(SweepScenarioParam, ParametersTheModelDoesNotReadAreRefused) {
  for (const char* param : {"link.handover.time_to_trigger_s", "beta_hof"}) {
    const FieldErrors errors = validate_sweep(spec_of(param, {0.16}), small_scenario("ideal"));
    ASSERT_EQ(errors.size(), 1u) << param;
    EXPECT_EQ(errors[0].field, "--param");
    EXPECT_NE(errors[0].allowed.find("needs link.handover.model a3"), std::string::npos);
  }
  const FieldErrors errors =
      validate_sweep(spec_of("link.handover_hysteresis_dB", {3.0}), small_scenario("a3"));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].allowed.find("link.handover.hysteresis_dB"), std::string::npos);
}

}  // namespace
}  // namespace skylink
