// Every subcommand refuses a scenario file with an unknown key or an out-of-range value,
// with exit code 2 and the key's dotted name on stderr.
#include <gtest/gtest.h>

#include "cli_test_support.hpp"

namespace skylink::test {
namespace {

class CliConfigErrors : public CliTest {
 protected:
  // Each subcommand with its required options, given a config file.
  std::vector<std::vector<std::string>> commands(const std::string& config) const {
    const std::string points = write("points.csv", "x_m,y_m,h_m\n0,0,150\n");
    return {{"probe", "--config", config, "--points", points},
            {"map", "--config", config, "--step", "100", "--out", file("map")},
            {"power", "--config", config},
            {"cells", "--config", config, "--out", file("cells.csv")},
            {"fly", "--config", config, "--policy", "ucb", "--out", file("fly"), "--no-plot"},
            {"sweep", "--config", config, "--param", "c", "--values", "1", "--runs", "1", "--out",
             file("sweep"), "--no-plot"}};
  }

  void expect_refused(const std::string& yaml, const std::string& field) const {
    const std::string config = write("bad.yaml", yaml);
    for (const auto& args : commands(config)) {
      SCOPED_TRACE(args[0]);
      const CliResult r = run(args);
      EXPECT_EQ(r.exit_code, 2) << r.err;
      EXPECT_NE(r.err.find(field), std::string::npos) << r.err;
    }
  }
};

TEST_F(CliConfigErrors, UnknownKeyIsNamed) {
  expect_refused("network:\n  area_m: [2000, 2000]\nmission:\n  segmentz: 20\n",
                 "mission.segmentz");
  expect_refused("uav:\n  power:\n    blade_power_W: 80\n", "uav.power.blade_power_W");
  expect_refused("radiomap:\n  enabled: false\n", "radiomap");
}

TEST_F(CliConfigErrors, OutOfRangeValueIsNamed) {
  expect_refused("network:\n  area_m: [2000, 2000]\nuav:\n  altitude_m: 500\n", "uav.altitude_m");
}

TEST_F(CliConfigErrors, MissingFileIsBadInput) {
  const CliResult r = run({"power", "--config", file("nowhere.yaml")});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("nowhere.yaml"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace skylink::test
