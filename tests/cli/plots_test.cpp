// The plots: gnuplot runs without a shell, so an output folder's name is only a name; a
// missing gnuplot and a failing one are told apart; --no-plot needs no gnuplot.
#include <gtest/gtest.h>

#include "cli_test_support.hpp"

namespace skylink::test {
namespace {

class CliPlots : public CliTest {
 protected:
  CliResult fly(const std::string& out, const std::vector<std::string>& env = {}) const {
    return run(
        {"fly", "--config", small_config(), "--policy", "random", "--seed", "3", "--out", out},
        env);
  }
  // Every file under the test folder called `name`.
  std::vector<std::filesystem::path> find(const std::string& name) const {
    std::vector<std::filesystem::path> found;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(path("."))) {
      if (entry.path().filename() == name) found.push_back(entry.path());
    }
    return found;
  }
};

TEST_F(CliPlots, OutFolderWithQuoteAndSemicolonIsOnlyAName) {
  // Through a shell this would run `touch INJECTED` (the command runs in the test folder).
  const std::string out = file("it's;touch INJECTED;'x");
  const CliResult r = fly(out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(is_png(std::filesystem::path(out) / "trajectory.png"));
  EXPECT_TRUE(find("INJECTED").empty()) << "a path reached a shell";
}

// trajectory.png: the path over a black outline, start and end markers at the first and the
// last sample, and a legend naming them (checked in the script that draws it).
TEST_F(CliPlots, TrajectoryHasAnOutlinedPathEndMarkersAndALegend) {
  const CliResult r = fly(file("a"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_TRUE(is_png(path("a/trajectory.png")));
  const std::string gp = read_text(path("a/trajectory.gp"));
  const auto samples = read_csv(path("a/samples.csv"));
  ASSERT_GE(samples.size(), 3U);
  const std::string ends = "$ends << EOD\n" + samples[1][1] + "," + samples[1][2] + "\n" +
                           samples.back()[1] + "," + samples.back()[2] + "\nEOD\n";
  EXPECT_NE(gp.find(ends), std::string::npos) << gp;
  for (const char* part : {"set key ", "using 2:3 with lines lw 6 lc rgb 'black' notitle",
                           "using 2:3:8 with lines lw 3 lc palette", "title 'connected'",
                           "title 'disconnected'", "$ends every ::0::0 with points",
                           "title 'start'", "$ends every ::1::1 with points", "title 'end'"}) {
    EXPECT_NE(gp.find(part), std::string::npos) << part << " missing from\n" << gp;
  }
  // The outline is drawn before (under) the coloured line.
  EXPECT_LT(gp.find("lw 6 lc rgb 'black'"), gp.find("lc palette notitle"));
}

TEST_F(CliPlots, MissingGnuplotIsToldApartAndTheDataIsWritten) {
  std::filesystem::create_directories(path("empty-bin"));
  const CliResult r = fly(file("a"), {"PATH=" + file("empty-bin")});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("gnuplot is not installed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("trajectory.png was not drawn"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("gnuplot failed"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::exists(path("a/summary.json")));
  EXPECT_TRUE(std::filesystem::exists(path("a/samples.csv")));
  EXPECT_FALSE(std::filesystem::exists(path("a/trajectory.png")));
}

TEST_F(CliPlots, FailingGnuplotIsToldApartAndLeavesNoPicture) {
  // A gnuplot that leaves a file where the plot would be, complains and fails.
  const std::string bin = fake_gnuplot_dir("echo junk > trajectory.png; echo 'broken' >&2; exit 3");
  const CliResult r = fly(file("a"), {"PATH=" + bin});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("gnuplot failed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("exit 3"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("broken"), std::string::npos) << r.err;  // gnuplot's own words
  EXPECT_EQ(r.err.find("not installed"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;  // gnuplot's output goes to stderr
  EXPECT_TRUE(std::filesystem::exists(path("a/summary.json")));
  EXPECT_FALSE(std::filesystem::exists(path("a/trajectory.png")));
}

TEST_F(CliPlots, NoPlotNeedsNoGnuplot) {
  std::filesystem::create_directories(path("empty-bin"));
  const std::vector<std::string> no_gnuplot{"PATH=" + file("empty-bin")};
  const CliResult map =
      run({"map", "--config", small_config(), "--step", "100", "--out", file("m"), "--no-plot"},
          no_gnuplot);
  EXPECT_EQ(map.exit_code, 0) << map.err;
  EXPECT_TRUE(std::filesystem::exists(path("m/grid.csv")));
  EXPECT_FALSE(std::filesystem::exists(path("m/coverage.png")));
  const CliResult fly = run(
      {"fly", "--config", small_config(), "--policy", "random", "--out", file("f"), "--no-plot"},
      no_gnuplot);
  EXPECT_EQ(fly.exit_code, 0) << fly.err;
}

TEST_F(CliPlots, MapDrawsBothFiguresIntoAnOddlyNamedFolder) {
  const std::string out = file("map $(touch INJECTED) \"q\"");
  const CliResult r = run({"map", "--config", small_config(), "--step", "100", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(is_png(std::filesystem::path(out) / "coverage.png"));
  EXPECT_TRUE(is_png(std::filesystem::path(out) / "cells.png"));
  EXPECT_TRUE(find("INJECTED").empty());
}

}  // namespace
}  // namespace skylink::test
