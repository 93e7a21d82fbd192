// load_valid_scenario(): load plus validation at a program's edge, every problem in one
// InputError.
#include <gtest/gtest.h>

#include "config_test_support.hpp"
#include "skylink/config/load_scenario.hpp"

namespace skylink {
namespace {

using test::has_error;

// The errors load_valid_scenario() throws for a file holding `text`; none if it returns.
FieldErrors thrown_errors(const std::string& text) {
  test::ScratchDir dir;
  const std::string path = dir.write("scenario.yaml", text);
  try {
    load_valid_scenario(path);
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), format_errors(e.errors()));
    return e.errors();
  }
  return {};
}

TEST(LoadValidScenario, ReturnsTheScenarioOfAGoodFile) {
  test::ScratchDir dir;
  const Scenario s = load_valid_scenario(dir.write("ok.yaml", "uav:\n  altitude_m: 100\n"));
  EXPECT_EQ(s.uav.altitude_m, 100.0);
}

TEST(LoadValidScenario, NegativeIsd) {
  const FieldErrors errors = thrown_errors("network:\n  isd_m: -1000\n");
  ASSERT_EQ(errors.size(), 1u) << format_errors(errors);
  EXPECT_EQ(errors[0].to_string(), "network.isd_m: got -1000, allowed > 0, finite");
}

TEST(LoadValidScenario, AltitudeBelowTheModelRange) {
  const FieldErrors errors = thrown_errors("uav:\n  altitude_m: 20\n");
  ASSERT_EQ(errors.size(), 1u) << format_errors(errors);
  EXPECT_EQ(errors[0].to_string(), "uav.altitude_m: got 20, allowed (22.5, 300]");
}

TEST(LoadValidScenario, AltitudeAboveTheModelRange) {
  EXPECT_TRUE(has_error(thrown_errors("uav:\n  altitude_m: 301\n"), "uav.altitude_m"));
}

TEST(LoadValidScenario, AltitudeNan) {
  const FieldErrors errors = thrown_errors("uav:\n  altitude_m: .nan\n");
  ASSERT_EQ(errors.size(), 1u) << format_errors(errors);
  EXPECT_EQ(errors[0].field, "uav.altitude_m");
  EXPECT_EQ(errors[0].value, ".nan");
}

TEST(LoadValidScenario, MinSpeedAboveMaxSpeed) {
  const FieldErrors errors = thrown_errors("uav:\n  v_min_mps: 20\n  v_max_mps: 10\n");
  ASSERT_EQ(errors.size(), 1u) << format_errors(errors);
  EXPECT_EQ(errors[0].to_string(), "uav.v_max_mps: got 10, allowed [20, 100]");
}

TEST(LoadValidScenario, BadEnum) {
  const FieldErrors errors = thrown_errors("mission:\n  boundary: wrap\n");
  ASSERT_EQ(errors.size(), 1u) << format_errors(errors);
  EXPECT_EQ(errors[0].to_string(), "mission.boundary: got wrap, allowed reflect or redraw");
}

TEST(LoadValidScenario, WeightsNotSummingToOne) {
  const FieldErrors errors =
      thrown_errors("learning:\n  objective_weights: [0.3, 0.3, 0.3, 0.3]\n");
  ASSERT_EQ(errors.size(), 1u) << format_errors(errors);
  EXPECT_EQ(errors[0].field, "learning.objective_weights");
  EXPECT_NE(errors[0].value.find("sum 1.2"), std::string::npos) << errors[0].value;
}

TEST(LoadValidScenario, LoadAndRangeErrorsComeTogether) {
  const FieldErrors errors =
      thrown_errors("network:\n  isd_m: -5\n  prb_total: 2.5\nuav:\n  altitude: 150\n");
  ASSERT_EQ(errors.size(), 3u) << format_errors(errors);
  // Load errors first, then range errors.
  EXPECT_EQ(errors[0].field, "network.prb_total");
  EXPECT_EQ(errors[1].field, "uav.altitude");
  EXPECT_EQ(errors[2].field, "network.isd_m");
}

TEST(LoadValidScenario, SyntaxErrorIsNotFollowedByRangeErrors) {
  const FieldErrors errors = thrown_errors("uav: [\n");
  ASSERT_EQ(errors.size(), 1u) << format_errors(errors);
  EXPECT_EQ(errors[0].allowed, "valid YAML");
}

TEST(LoadValidScenario, MissingFileThrows) {
  EXPECT_THROW(load_valid_scenario("no-such-dir/no-such-file.yaml"), InputError);
}

}  // namespace
}  // namespace skylink
