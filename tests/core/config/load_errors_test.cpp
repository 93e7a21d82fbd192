// Bad scenario input, one class per test: each must be reported as a FieldError naming the
// exact field, and no load error may leave a scenario behind.
#include <gtest/gtest.h>

#include "config_test_support.hpp"
#include "skylink/config/load_scenario.hpp"

namespace skylink {
namespace {

using test::find_error;
using test::has_error;

// Loads text that must fail and returns its errors.
FieldErrors load_errors(const std::string& text) {
  ScenarioLoad load = load_scenario_text(text);
  EXPECT_FALSE(load.scenario.has_value());
  EXPECT_FALSE(load.errors.empty());
  return load.errors;
}

TEST(LoadErrors, UnknownTopLevelKey) {
  const FieldErrors errors = load_errors("netwrok:\n  isd_m: 500\n");
  ASSERT_TRUE(has_error(errors, "netwrok"));
  const std::string& allowed = find_error(errors, "netwrok")->allowed;
  EXPECT_NE(allowed.find("did you mean network?"), std::string::npos) << allowed;
  EXPECT_NE(allowed.find("network, antenna, channel, link, uav, mission, learning, radio_map"),
            std::string::npos)
      << allowed;
}

TEST(LoadErrors, UnknownNestedKey) {
  const FieldErrors errors = load_errors("network:\n  isd: 500\n");
  ASSERT_EQ(errors.size(), 1u) << format_errors(errors);
  EXPECT_EQ(errors[0].field, "network.isd");
  EXPECT_EQ(errors[0].value, "500");
  EXPECT_NE(errors[0].allowed.find("did you mean isd_m?"), std::string::npos);
  EXPECT_NE(errors[0].allowed.find("network keys are layout, cells_csv, isd_m"), std::string::npos)
      << errors[0].allowed;
}

TEST(LoadErrors, UnknownKeyTwoLevelsDown) {
  const FieldErrors errors = load_errors("uav:\n  power:\n    rotor_radius_m: 0.4\n");
  ASSERT_TRUE(has_error(errors, "uav.power.rotor_radius_m"));
  EXPECT_NE(find_error(errors, "uav.power.rotor_radius_m")->allowed.find("uav.power keys are"),
            std::string::npos);
}

TEST(LoadErrors, UnknownKeyInLinkHandover) {
  const FieldErrors errors = load_errors("link:\n  handover:\n    time_to_triger_s: 0.16\n");
  ASSERT_EQ(errors.size(), 1u) << format_errors(errors);
  EXPECT_EQ(errors[0].field, "link.handover.time_to_triger_s");
  EXPECT_EQ(errors[0].value, "0.16");
  EXPECT_NE(errors[0].allowed.find("did you mean time_to_trigger_s?"), std::string::npos)
      << errors[0].allowed;
  EXPECT_NE(errors[0].allowed.find("link.handover keys are model, l1_period_s"), std::string::npos)
      << errors[0].allowed;
}

TEST(LoadErrors, UnknownKeyInLinkHandoverRlf) {
  const FieldErrors errors = load_errors("link:\n  handover:\n    rlf:\n      t311_s: 1\n");
  ASSERT_EQ(errors.size(), 1u) << format_errors(errors);
  EXPECT_EQ(errors[0].field, "link.handover.rlf.t311_s");
  EXPECT_NE(errors[0].allowed.find("did you mean t310_s?"), std::string::npos) << errors[0].allowed;
  EXPECT_NE(errors[0].allowed.find("link.handover.rlf keys are enabled, q_out_dB"),
            std::string::npos)
      << errors[0].allowed;
}

TEST(LoadErrors, UnknownKeyWithoutValueShowsNull) {
  const FieldErrors errors = load_errors("link:\n  hysteresis:\n");
  ASSERT_TRUE(has_error(errors, "link.hysteresis"));
  EXPECT_EQ(find_error(errors, "link.hysteresis")->value, "null");
}

TEST(LoadErrors, TextForANumber) {
  const FieldErrors errors = load_errors("network:\n  isd_m: abc\n");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].field, "network.isd_m");
  EXPECT_EQ(errors[0].value, "abc");
  EXPECT_EQ(errors[0].allowed, "a number");
}

TEST(LoadErrors, NumberWithUnitIsNotANumber) {
  EXPECT_TRUE(has_error(load_errors("uav:\n  altitude_m: 150 m\n"), "uav.altitude_m"));
}

TEST(LoadErrors, QuotedNumberIsAString) {
  const FieldErrors errors = load_errors("network:\n  isd_m: \"1000\"\n");
  ASSERT_TRUE(has_error(errors, "network.isd_m"));
  EXPECT_EQ(find_error(errors, "network.isd_m")->value, "\"1000\"");
}

TEST(LoadErrors, ListForANumber) {
  EXPECT_TRUE(has_error(load_errors("uav:\n  altitude_m: [150]\n"), "uav.altitude_m"));
}

TEST(LoadErrors, NullForANumberIsMissing) {
  const FieldErrors errors = load_errors("uav:\n  altitude_m:\n");
  ASSERT_TRUE(has_error(errors, "uav.altitude_m"));
  EXPECT_EQ(find_error(errors, "uav.altitude_m")->to_string(),
            "uav.altitude_m: missing, allowed a number");
}

TEST(LoadErrors, ScalarWhereAListIsExpected) {
  const FieldErrors errors = load_errors("network:\n  area_m: 6000\n");
  ASSERT_TRUE(has_error(errors, "network.area_m"));
  EXPECT_EQ(find_error(errors, "network.area_m")->allowed, "a list of 2 numbers");
}

TEST(LoadErrors, ListOfTheWrongLength) {
  const FieldErrors errors = load_errors(
      "network:\n  area_m: [6000, 6000, 100]\nlearning:\n  objective_weights: [0.5, "
      "0.5]\n");
  ASSERT_EQ(errors.size(), 2u) << format_errors(errors);
  ASSERT_TRUE(has_error(errors, "network.area_m"));
  EXPECT_EQ(find_error(errors, "network.area_m")->value, "[6000, 6000, 100]");
  ASSERT_TRUE(has_error(errors, "learning.objective_weights"));
  EXPECT_EQ(find_error(errors, "learning.objective_weights")->allowed, "a list of 4 numbers");
}

TEST(LoadErrors, BadListElementNamesItsIndex) {
  const FieldErrors errors = load_errors("network:\n  sector_azimuths_deg: [30, east, 270]\n");
  ASSERT_EQ(errors.size(), 1u) << format_errors(errors);
  EXPECT_EQ(errors[0].field, "network.sector_azimuths_deg[1]");
  EXPECT_EQ(errors[0].value, "east");
}

TEST(LoadErrors, IntegerFieldRejectsAFraction) {
  const FieldErrors errors = load_errors("network:\n  prb_total: 2.5\nmission:\n  segments: 1e2\n");
  ASSERT_TRUE(has_error(errors, "network.prb_total"));
  EXPECT_EQ(find_error(errors, "network.prb_total")->value, "2.5");
  EXPECT_EQ(find_error(errors, "network.prb_total")->allowed, "an integer");
  EXPECT_TRUE(has_error(errors, "mission.segments"));
}

TEST(LoadErrors, IntegerFieldRejectsOverflow) {
  EXPECT_TRUE(has_error(load_errors("antenna:\n  elements: 99999999999\n"), "antenna.elements"));
}

TEST(LoadErrors, SeedIsAnUnsigned64BitInteger) {
  EXPECT_TRUE(has_error(load_errors("mission:\n  seed: -1\n"), "mission.seed"));
  // 2^64 is one past the largest seed.
  EXPECT_TRUE(has_error(load_errors("mission:\n  seed: 18446744073709551616\n"), "mission.seed"));
  EXPECT_TRUE(has_error(load_errors("mission:\n  seed: 1.5\n"), "mission.seed"));
}

TEST(LoadErrors, BooleanIsTrueOrFalseOnly) {
  const FieldErrors errors = load_errors("antenna:\n  array_gain: yes\n");
  ASSERT_TRUE(has_error(errors, "antenna.array_gain"));
  EXPECT_EQ(find_error(errors, "antenna.array_gain")->allowed, "true or false");
}

TEST(LoadErrors, MapForAString) {
  EXPECT_TRUE(has_error(load_errors("network:\n  layout: {kind: hex}\n"), "network.layout"));
}

TEST(LoadErrors, SectionThatIsNotAMap) {
  const FieldErrors errors = load_errors("network: 5\nuav:\n  power: [1, 2]\n");
  EXPECT_TRUE(has_error(errors, "network"));
  EXPECT_TRUE(has_error(errors, "uav.power"));
}

TEST(LoadErrors, DuplicateKey) {
  const FieldErrors errors = load_errors("uav:\n  altitude_m: 100\n  altitude_m: 120\n");
  ASSERT_EQ(errors.size(), 1u) << format_errors(errors);
  EXPECT_EQ(errors[0].field, "uav.altitude_m");
  EXPECT_EQ(errors[0].value, "120");
  EXPECT_EQ(errors[0].allowed, "each key at most once");
}

TEST(LoadErrors, SyntaxErrorInTextNamesLine) {
  const FieldErrors errors = load_errors("network:\n  area_m: [6000,\nuav:\n  altitude_m: 1\n");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].field, "<text>");
  EXPECT_NE(errors[0].value.find("line "), std::string::npos) << errors[0].value;
  EXPECT_EQ(errors[0].allowed, "valid YAML");
}

TEST(LoadErrors, SyntaxErrorInFileNamesFileAndLine) {
  test::ScratchDir dir;
  // The tab before "isd_m" is not allowed as indentation in YAML; yaml-cpp stops on line 2.
  const std::string path = dir.write("bad.yaml", "network:\n\tisd_m: 500\n");
  ScenarioLoad load = load_scenario_file(path);
  ASSERT_FALSE(load.scenario.has_value());
  ASSERT_EQ(load.errors.size(), 1u);
  EXPECT_EQ(load.errors[0].field, path);
  EXPECT_NE(load.errors[0].value.find("line 2"), std::string::npos) << load.errors[0].value;
}

TEST(LoadErrors, TopLevelListIsAnError) {
  const FieldErrors errors = load_errors("- network\n- uav\n");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].field, "<text>");
  EXPECT_EQ(errors[0].value, "[network, uav]");
  EXPECT_NE(errors[0].allowed.find("a map of sections: network, antenna"), std::string::npos);
}

TEST(LoadErrors, TopLevelListInAFileNamesTheFile) {
  test::ScratchDir dir;
  const std::string path = dir.write("list.yaml", "- 1\n- 2\n");
  ScenarioLoad load = load_scenario_file(path);
  EXPECT_FALSE(load.scenario.has_value());
  EXPECT_TRUE(has_error(load.errors, path));
}

TEST(LoadErrors, TopLevelScalarIsAnError) {
  EXPECT_TRUE(has_error(load_errors("just some words\n"), "<text>"));
}

TEST(LoadErrors, SeveralDocumentsAreAnError) {
  EXPECT_TRUE(has_error(load_errors("uav: {}\n---\nuav: {}\n"), "<text>"));
}

// yaml-cpp 0.7 loops forever on a stray ',' in YAML::LoadAll (its issue #1040); the loader
// must report it as a syntax error instead, quickly and without running out of memory.
TEST(LoadErrors, StrayCommaIsASyntaxError) {
  for (const std::string text : {",\n", ",\nnetwork:\n  isd_m: 500\n", "\n  ,\n"}) {
    const FieldErrors errors = load_errors(text);
    ASSERT_EQ(errors.size(), 1u) << format_errors(errors);
    EXPECT_EQ(errors[0].field, "<text>");
    EXPECT_NE(errors[0].value.find("unexpected ','"), std::string::npos) << errors[0].value;
    EXPECT_EQ(errors[0].allowed, "valid YAML");
  }
  const FieldErrors errors = load_errors("network: {}\n---\n,\n");
  EXPECT_TRUE(has_error(errors, "<text>"));
}

TEST(LoadErrors, MissingFile) {
  test::ScratchDir dir;
  const std::string path = (dir.path() / "absent.yaml").string();
  ScenarioLoad load = load_scenario_file(path);
  EXPECT_FALSE(load.scenario.has_value());
  ASSERT_TRUE(has_error(load.errors, path));
  EXPECT_EQ(find_error(load.errors, path)->value, "no such file");
}

TEST(LoadErrors, DirectoryIsNotAFile) {
  test::ScratchDir dir;
  ScenarioLoad load = load_scenario_file(dir.path().string());
  EXPECT_FALSE(load.scenario.has_value());
  EXPECT_TRUE(has_error(load.errors, dir.path().string()));
}

TEST(LoadErrors, GiantFileIsRefusedUnread) {
  test::ScratchDir dir;
  const std::string path = dir.write("giant.yaml", "");
  std::filesystem::resize_file(path, std::uintmax_t{17} << 20);  // sparse: 17 MiB of zeros
  ScenarioLoad load = load_scenario_file(path);
  ASSERT_TRUE(has_error(load.errors, path));
  EXPECT_EQ(find_error(load.errors, path)->allowed, "a file of at most 16 MiB");
}

TEST(LoadErrors, FileWithThreeErrorsReportsAllThree) {
  test::ScratchDir dir;
  const std::string path = dir.write("three.yaml", R"(network:
  isd_m: far          # not a number
  area_m: [6000]      # one number short
uav:
  speed_mps: 10       # no such key
)");
  ScenarioLoad load = load_scenario_file(path);
  EXPECT_FALSE(load.scenario.has_value());
  ASSERT_EQ(load.errors.size(), 3u) << format_errors(load.errors);
  EXPECT_TRUE(has_error(load.errors, "network.isd_m"));
  EXPECT_TRUE(has_error(load.errors, "network.area_m"));
  EXPECT_TRUE(has_error(load.errors, "uav.speed_mps"));
}

TEST(LoadErrors, LongValuesAreShortenedInMessages) {
  std::string list = "[";
  for (int i = 0; i < 500; ++i) list += "1, ";
  list += "1]";
  const FieldErrors errors = load_errors("network:\n  area_m: " + list + "\n");
  ASSERT_TRUE(has_error(errors, "network.area_m"));
  const std::string& value = find_error(errors, "network.area_m")->value;
  EXPECT_LE(value.size(), 90u);
  EXPECT_EQ(value.substr(value.size() - 3), "...");
}

}  // namespace
}  // namespace skylink
