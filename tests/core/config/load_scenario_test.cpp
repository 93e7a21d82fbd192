// Loading well-formed scenario text and files: defaults, every value type, path resolution.
#include "skylink/config/load_scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "config_test_support.hpp"

namespace skylink {
namespace {

using test::expect_same_scenario;

Scenario load_ok(const std::string& text, const std::string& base_dir = ".") {
  ScenarioLoad load = load_scenario_text(text, base_dir);
  EXPECT_TRUE(load.errors.empty()) << format_errors(load.errors);
  return load.scenario.value_or(Scenario{});
}

TEST(LoadScenario, EmptyTextGivesDefaults) {
  ScenarioLoad load = load_scenario_text("");
  ASSERT_TRUE(load.scenario.has_value());
  EXPECT_TRUE(load.errors.empty());
  expect_same_scenario(*load.scenario, Scenario{});
}

TEST(LoadScenario, CommentOnlyTextGivesDefaults) {
  expect_same_scenario(load_ok("# nothing but a comment\n\n# and another\n"), Scenario{});
}

TEST(LoadScenario, EmptyFileGivesDefaults) {
  test::ScratchDir dir;
  ScenarioLoad load = load_scenario_file(dir.write("empty.yaml", ""));
  ASSERT_TRUE(load.scenario.has_value()) << format_errors(load.errors);
  expect_same_scenario(*load.scenario, Scenario{});
}

TEST(LoadScenario, EmptySectionsKeepDefaults) {
  expect_same_scenario(load_ok("network:\nuav:\n  power:\nlearning: {}\n"), Scenario{});
}

TEST(LoadScenario, MissingKeysKeepDefaults) {
  const Scenario scenario = load_ok("uav:\n  altitude_m: 100\n");
  Scenario expected;
  expected.uav.altitude_m = 100.0;
  expect_same_scenario(scenario, expected);
}

TEST(LoadScenario, ReadsEveryValueType) {
  const Scenario s = load_ok(R"(network:
  layout: csv
  cells_csv: /plans/cells.csv
  area_m: [4000.5, 3e3]
  prb_total: +25
  sector_azimuths_deg:
    - 0
    - -90.25
antenna:
  array_gain: true
  elements: 16
uav:
  power:
    induced_power_W: 1.5e2
mission:
  seed: 18446744073709551615
  boundary: "redraw"
learning:
  objective_weights: [0.1, 0.2, 0.3, 0.4]
  window_segments: -3
radio_map:
  enabled: False
  refine: false
  cache_dir: 'cache dir'
)");
  EXPECT_EQ(s.network.layout, "csv");
  EXPECT_EQ(s.network.cells_csv, "/plans/cells.csv");
  EXPECT_EQ(s.network.area_m, (std::array<double, 2>{4000.5, 3000.0}));
  EXPECT_EQ(s.network.prb_total, 25);
  EXPECT_EQ(s.network.sector_azimuths_deg, (std::vector<double>{0.0, -90.25}));
  EXPECT_TRUE(s.antenna.array_gain);
  EXPECT_EQ(s.antenna.elements, 16);
  EXPECT_EQ(s.uav.power.induced_power_W, 150.0);
  EXPECT_EQ(s.mission.seed, std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(s.mission.boundary, "redraw");
  EXPECT_EQ(s.learning.objective_weights, (std::array<double, 4>{0.1, 0.2, 0.3, 0.4}));
  EXPECT_EQ(s.learning.window_segments, -3);  // a range problem, for validate_scenario()
  EXPECT_FALSE(s.radio_map.enabled);
  EXPECT_FALSE(s.radio_map.refine);
  EXPECT_EQ(s.radio_map.cache_dir, "cache dir");
}

TEST(LoadScenario, ReadsYamlSpecialFloats) {
  // Non-finite values load; validate_scenario() is what refuses them.
  const Scenario s = load_ok("uav:\n  altitude_m: .nan\n  v_max_mps: .inf\n  v_min_mps: -.Inf\n");
  EXPECT_TRUE(std::isnan(s.uav.altitude_m));
  EXPECT_EQ(s.uav.v_max_mps, std::numeric_limits<double>::infinity());
  EXPECT_EQ(s.uav.v_min_mps, -std::numeric_limits<double>::infinity());
}

TEST(LoadScenario, NullStringMeansEmpty) {
  EXPECT_EQ(load_ok("radio_map:\n  cache_dir:\n").radio_map.cache_dir, "");
}

TEST(LoadScenario, EmptyListIsReadAsEmpty) {
  // An empty sector list loads; validate_scenario() refuses it.
  EXPECT_TRUE(load_ok("network:\n  sector_azimuths_deg: []\n").network.sector_azimuths_deg.empty());
}

TEST(LoadScenario, RelativeCellsCsvIsResolvedAgainstTheFileDirectory) {
  test::ScratchDir dir;
  ScenarioLoad load = load_scenario_file(
      dir.write("site/scenario.yaml", "network:\n  cells_csv: plans/cells.csv\n"));
  ASSERT_TRUE(load.scenario.has_value()) << format_errors(load.errors);
  EXPECT_EQ(load.scenario->network.cells_csv, (dir.path() / "site/plans/cells.csv").string());
}

TEST(LoadScenario, RelativeCellsCsvInTextIsResolvedAgainstBaseDir) {
  EXPECT_EQ(load_ok("network:\n  cells_csv: cells.csv\n", "plans").network.cells_csv,
            "plans/cells.csv");
  EXPECT_EQ(load_ok("network:\n  cells_csv: ./cells.csv\n").network.cells_csv, "cells.csv");
}

TEST(LoadScenario, AbsoluteCellsCsvIsKept) {
  EXPECT_EQ(load_ok("network:\n  cells_csv: /srv/cells.csv\n", "plans").network.cells_csv,
            "/srv/cells.csv");
}

TEST(ScenarioKeyPaths, ListsNestedKeysInFileOrder) {
  const auto keys = scenario_key_paths();
  ASSERT_FALSE(keys.empty());
  EXPECT_EQ(keys.front(), "network.layout");
  EXPECT_EQ(keys.back(), "radio_map.cache_dir");
  EXPECT_NE(std::find(keys.begin(), keys.end(), "uav.power.induced_power_W"), keys.end());
  EXPECT_NE(std::find(keys.begin(), keys.end(), "learning.objective_weights"), keys.end());
  EXPECT_NE(std::find(keys.begin(), keys.end(), "link.handover.rlf.t310_s"), keys.end());
  // 9 network + 9 antenna + 3 channel + 5 link + 13 link.handover + 7 link.handover.rlf
  // + 5 uav + 8 power + 6 mission + 10 learning + 4 radio_map, counted from scenario.hpp.
  EXPECT_EQ(keys.size(), 79u);
}

}  // namespace
}  // namespace skylink
