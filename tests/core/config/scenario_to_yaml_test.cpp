// scenario_to_yaml(): the layout it writes, and that what it writes loads back unchanged.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>

#include "config_test_support.hpp"
#include "skylink/config/load_scenario.hpp"

namespace skylink {
namespace {

using test::expect_same_scenario;

Scenario round_trip(const Scenario& scenario) {
  const std::string yaml = scenario_to_yaml(scenario);
  ScenarioLoad load = load_scenario_text(yaml);
  EXPECT_TRUE(load.errors.empty()) << format_errors(load.errors) << "\n" << yaml;
  return load.scenario.value_or(Scenario{});
}

// Every field moved off its default, with values that need all 17 significant digits, strings
// that need quoting and the extremes of the integer types.
Scenario unusual_scenario() {
  Scenario s;
  s.network.layout = "csv";
  s.network.cells_csv = "plans/cells: \"east\" \\ v2\t.csv";
  s.network.isd_m = 0.1 + 0.2;  // 0.30000000000000004, not 0.3
  s.network.area_m = {1.0 / 3.0, 2.0 / 3.0};
  s.network.bs_height_m = 1e-300;
  s.network.tx_power_dBm = -4.9406564584124654e-324;  // the smallest subnormal, negated
  s.network.prb_total = std::numeric_limits<int>::max();
  s.network.carrier_GHz = 3.5;
  s.network.sector_azimuths_deg = {0.0, -0.0, 123.456789012345678, 1e22, -1e-7};
  s.antenna.elements = std::numeric_limits<int>::min();
  s.antenna.spacing_wavelengths = 0.7;
  s.antenna.electrical_tilt_deg = 95.5;
  s.antenna.element_gain_dBi = -3.0;
  s.antenna.array_gain = true;
  s.antenna.vertical_beamwidth_deg = 10.0;
  s.antenna.horizontal_beamwidth_deg = 70.0;
  s.antenna.vertical_sidelobe_dB = 20.0;
  s.antenna.front_back_ratio_dB = 25.0;
  s.channel.nakagami_m_los = 2.5;
  s.channel.nakagami_m_nlos = 0.75;
  s.channel.noise_dBm_per_Hz = -170.0;
  s.link.prb_uav = 3;
  s.link.prb_bandwidth_Hz = 360'000.0;
  s.link.target_rate_bps = 2e6;
  s.link.handover_hysteresis_dB = 3.0;
  s.link.rate_step = 0.25;
  s.link.handover.model = "a3";
  s.link.handover.l1_period_s = 0.01;
  s.link.handover.l3_period_s = 0.1 + 0.2;  // 0.30000000000000004
  s.link.handover.filter_coefficient = 19;
  s.link.handover.a3_offset_dB = -1.5;
  s.link.handover.hysteresis_dB = 0.5;
  s.link.handover.time_to_trigger_s = 0.48;
  s.link.handover.preparation_s = 0.1;
  s.link.handover.execution_s = 0.03;
  s.link.handover.ping_pong_s = 2.0;
  s.link.handover.measured_cells = 16;
  s.link.handover.fading = false;
  s.link.handover.los_state_distance_m = 25.0;
  s.link.handover.rlf.enabled = false;
  s.link.handover.rlf.q_out_dB = -10.0;
  s.link.handover.rlf.q_in_dB = -4.0;
  s.link.handover.rlf.n310 = 20;
  s.link.handover.rlf.n311 = 10;
  s.link.handover.rlf.t310_s = 2.0;
  s.link.handover.rlf.reestablishment_s = 0.25;
  s.uav.altitude_m = 299.99999999999994;  // the double just below 300
  s.uav.v_min_mps = 2.0;
  s.uav.v_max_mps = 25.0;
  s.uav.v_step_mps = 0.5;
  s.uav.a_max_mps2 = 3.0;
  s.uav.power.blade_profile_power_W = 80.0;
  s.uav.power.induced_power_W = 90.0;
  s.uav.power.tip_speed_mps = 110.0;
  s.uav.power.induced_velocity_mps = 4.5;
  s.uav.power.fuselage_drag_ratio = 0.5;
  s.uav.power.air_density_kg_per_m3 = 1.2;
  s.uav.power.rotor_solidity = 0.06;
  s.uav.power.rotor_disc_area_m2 = 0.6;
  s.mission.path_length_m = 5'000.0;
  s.mission.segments = 100;
  s.mission.leg_length_m = 500.0;
  s.mission.boundary = "redraw";
  s.mission.sample_spacing_m = 2.0;
  s.mission.seed = std::numeric_limits<std::uint64_t>::max();
  s.learning.beta_v = 2.0;
  s.learning.beta_d = 0.0;
  s.learning.beta_h = 5.0;
  s.learning.beta_p = 0.5;
  s.learning.beta_hof = 3.0;
  s.learning.beta_pp = 0.125;
  s.learning.c = 1.4142135623730951;
  s.learning.window_segments = 20;
  s.learning.discount = 0.99;
  s.learning.objective_weights = {0.1, 0.2, 0.3, 0.4};
  s.radio_map.enabled = false;
  s.radio_map.step_m = 5.0;
  s.radio_map.refine = false;
  s.radio_map.cache_dir = "true";  // a word other YAML readers would take for a boolean
  return s;
}

// Dotted paths of the leaves of a YAML map, in document order.
void collect_leaf_paths(const YAML::Node& node, const std::string& prefix,
                        std::vector<std::string>& paths) {
  for (const auto& item : node) {
    const std::string path = prefix + item.first.Scalar();
    if (item.second.IsMap()) {
      collect_leaf_paths(item.second, path + ".", paths);
    } else {
      paths.push_back(path);
    }
  }
}

TEST(ScenarioToYaml, DefaultsRoundTrip) {
  expect_same_scenario(round_trip(Scenario{}), Scenario{});
}

TEST(ScenarioToYaml, EveryFieldRoundTripsExactly) {
  const Scenario original = unusual_scenario();
  const Scenario back = round_trip(original);
  expect_same_scenario(back, original);
  EXPECT_TRUE(std::signbit(back.network.sector_azimuths_deg[1]));  // -0.0 keeps its sign
  EXPECT_EQ(scenario_to_yaml(back), scenario_to_yaml(original));
}

TEST(ScenarioToYaml, EmptyListRoundTrips) {
  Scenario s;
  s.network.sector_azimuths_deg.clear();
  expect_same_scenario(round_trip(s), s);
}

TEST(ScenarioToYaml, NonFiniteValuesRoundTrip) {
  Scenario s;
  s.uav.altitude_m = std::numeric_limits<double>::quiet_NaN();
  s.uav.v_max_mps = std::numeric_limits<double>::infinity();
  s.uav.v_min_mps = -std::numeric_limits<double>::infinity();
  const std::string yaml = scenario_to_yaml(s);
  EXPECT_NE(yaml.find("  altitude_m: .nan\n"), std::string::npos) << yaml;
  const Scenario back = round_trip(s);
  EXPECT_TRUE(std::isnan(back.uav.altitude_m));
  EXPECT_EQ(back.uav.v_max_mps, s.uav.v_max_mps);
  EXPECT_EQ(back.uav.v_min_mps, s.uav.v_min_mps);
}

TEST(ScenarioToYaml, WritesEveryKeyOnce) {
  std::vector<std::string> paths;
  collect_leaf_paths(YAML::Load(scenario_to_yaml(Scenario{})), "", paths);
  EXPECT_EQ(paths, scenario_key_paths());
}

TEST(ScenarioToYaml, LayoutMatchesPaperYaml) {
  const std::string yaml = scenario_to_yaml(Scenario{});
  EXPECT_EQ(yaml.rfind("# ", 0), 0u);  // a header comment first
  EXPECT_NE(yaml.find("\nnetwork:\n  layout: hex\n  cells_csv: \"\"\n  isd_m: 1000\n"),
            std::string::npos)
      << yaml;
  EXPECT_NE(yaml.find("  area_m: [6000, 6000]\n"), std::string::npos);
  EXPECT_NE(yaml.find("\n\nantenna:\n"), std::string::npos);  // blank line between sections
  EXPECT_NE(yaml.find("  a_max_mps2: 5\n  power:\n    blade_profile_power_W: 79.856\n"),
            std::string::npos);
  EXPECT_NE(yaml.find("  objective_weights: [0.25, 0.25, 0.25, 0.25]\n"), std::string::npos);
  EXPECT_NE(yaml.find("  rate_step: 0.75\n  handover:\n    model: ideal\n"), std::string::npos)
      << yaml;
  EXPECT_NE(yaml.find("    los_state_distance_m: 50\n    rlf:\n      enabled: true\n"),
            std::string::npos)
      << yaml;
  EXPECT_NE(yaml.find("      reestablishment_s: 0.5\n\nuav:\n"), std::string::npos) << yaml;
}

TEST(ScenarioToYaml, NumbersUseTheShortestExactText) {
  Scenario s;
  s.network.isd_m = 0.1;  // shortest text "0.1", though %.17g would print 0.10000000000000001
  s.network.bs_height_m = 0.1 + 0.2;  // needs 17 digits
  const std::string yaml = scenario_to_yaml(s);
  EXPECT_NE(yaml.find("  isd_m: 0.1\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("  bs_height_m: 0.30000000000000004\n"), std::string::npos) << yaml;
}

TEST(ScenarioToYaml, QuotesStringsThatNeedIt) {
  const std::string yaml = scenario_to_yaml(unusual_scenario());
  EXPECT_NE(yaml.find("  cells_csv: \"plans/cells: \\\"east\\\" \\\\ v2\\x09.csv\"\n"),
            std::string::npos)
      << yaml;
  EXPECT_NE(yaml.find("  cache_dir: \"true\"\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("  boundary: redraw\n"), std::string::npos) << yaml;
}

}  // namespace
}  // namespace skylink
