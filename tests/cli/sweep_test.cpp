// `skylink sweep`: one row per value and policy, identical for any thread count, and every
// bad option refused by name.
#include <gtest/gtest.h>

#include "cli_test_support.hpp"

namespace skylink::test {
namespace {

class CliSweep : public CliTest {
 protected:
  CliResult sweep(std::vector<std::string> extra, const std::string& out) const {
    std::vector<std::string> args{"sweep", "--config", small_config(), "--out", file(out)};
    args.insert(args.end(), extra.begin(), extra.end());
    return run(args);
  }
};

TEST_F(CliSweep, RowsPerValueAndPolicyIdenticalForAnyThreadCount) {
  const std::vector<std::string> common{"--param", "beta_v", "--values",   "0.5,2",
                                        "--runs",  "4",      "--policies", "ucb,thompson"};
  std::vector<std::string> one = common, two = common;
  one.insert(one.end(), {"--threads", "1"});  // with the plot
  two.insert(two.end(), {"--threads", "2", "--no-plot"});
  const CliResult r1 = sweep(one, "t1");
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  const CliResult r2 = sweep(two, "t2");
  ASSERT_EQ(r2.exit_code, 0) << r2.err;

  const std::string csv = read_text(path("t1/sweep.csv"));
  EXPECT_EQ(csv, read_text(path("t2/sweep.csv")));
  EXPECT_TRUE(is_png(path("t1/sweep.png")));
  EXPECT_FALSE(std::filesystem::exists(path("t2/sweep.png")));

  const auto rows = parse_csv_text(csv);
  ASSERT_EQ(rows.size(), 1u + 2u * 3u);  // header + 2 values x (random + 2 learners)
  const auto& h = rows[0];
  ASSERT_GE(h.size(), 7u);
  EXPECT_EQ(h[0], "param");
  EXPECT_EQ(h[1], "value");
  EXPECT_EQ(h[2], "policy");
  EXPECT_EQ(h[3], "runs");
  const auto column = [&h](const std::string& name) {
    return static_cast<std::size_t>(std::find(h.begin(), h.end(), name) - h.begin());
  };
  ASSERT_LT(column("f"), h.size());
  EXPECT_EQ(column("f_lo"), column("f") + 1);
  EXPECT_EQ(column("f_hi"), column("f") + 2);
  for (const char* pi :
       {"speed_mps", "travel_time_s", "mean_power_W", "disconnected_s", "ho_rate_per_s", "energy_J",
        "ho_failures", "rlfs", "ping_pongs", "interruption_s"}) {
    EXPECT_NE(std::find(h.begin(), h.end(), std::string(pi) + "_mean"), h.end()) << pi;
    EXPECT_NE(std::find(h.begin(), h.end(), std::string(pi) + "_ci95"), h.end()) << pi;
  }
  const std::vector<std::string> policies{"random", "ucb", "thompson"};
  for (std::size_t k = 1; k < rows.size(); ++k) {
    SCOPED_TRACE("row " + std::to_string(k));
    ASSERT_EQ(rows[k].size(), h.size());
    EXPECT_EQ(rows[k][0], "beta_v");
    EXPECT_EQ(rows[k][1], k <= 3 ? "0.5" : "2");
    EXPECT_EQ(rows[k][2], policies[(k - 1) % 3]);
    EXPECT_EQ(rows[k][3], "4");
    if (rows[k][2] == "random") {  // the benchmark against itself
      EXPECT_EQ(rows[k][column("f")], "1");
      EXPECT_EQ(rows[k][column("f_lo")], "1");
      EXPECT_EQ(rows[k][column("f_hi")], "1");
    }
    // The ideal model has none of the a3 events.
    for (const char* pi :
         {"ho_failures_mean", "rlfs_mean", "ping_pongs_mean", "interruption_s_mean"}) {
      EXPECT_EQ(rows[k][column(pi)], "0") << pi;
    }
  }

  // runs.csv: every mission, and its means are sweep.csv's.
  const auto runs = parse_csv_text(read_text(path("t1/runs.csv")));
  ASSERT_EQ(runs.size(), 1u + 2u * 3u * 4u);
  const auto& rh = runs[0];
  const auto run_column = [&rh](const std::string& name) {
    return static_cast<std::size_t>(std::find(rh.begin(), rh.end(), name) - rh.begin());
  };
  ASSERT_LT(run_column("travel_time_s"), rh.size());
  for (std::size_t k = 1; k < rows.size(); ++k) {
    double sum_s = 0.0;
    int n = 0;
    for (std::size_t r = 1; r < runs.size(); ++r) {
      if (runs[r][run_column("value")] == rows[k][1] &&
          runs[r][run_column("policy")] == rows[k][2]) {
        sum_s += std::stod(runs[r][run_column("travel_time_s")]);
        ++n;
      }
    }
    ASSERT_EQ(n, 4) << "row " << k;
    EXPECT_NEAR(sum_s / n, std::stod(rows[k][column("travel_time_s_mean")]), 1e-9 * sum_s)
        << "row " << k;
  }
}

struct BadSweep {
  const char* name;
  std::vector<std::string> args;
  const char* option;  // what stderr must name
};

void PrintTo(const BadSweep& bad, std::ostream* os) {
  *os << bad.name;
}

class CliSweepBadInput : public CliSweep, public ::testing::WithParamInterface<BadSweep> {};

TEST_P(CliSweepBadInput, ExitsTwoNamingTheOption) {
  std::vector<std::string> args{"--no-plot"};
  args.insert(args.end(), GetParam().args.begin(), GetParam().args.end());
  const CliResult r = sweep(args, "out");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(GetParam().option), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(path("out/sweep.csv")));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CliSweepBadInput,
    ::testing::Values(
        BadSweep{"UnknownParam", {"--param", "beta_x", "--values", "1", "--runs", "2"}, "--param"},
        // A scenario parameter's value is checked as that key, and the error names both.
        BadSweep{"AltitudeOutOfRange",
                 {"--param", "uav.altitude_m", "--values", "150,20", "--runs", "2"},
                 "--values (uav.altitude_m)"},
        BadSweep{
            "TimeToTriggerNotInTheSet",
            {"--param", "link.handover.time_to_trigger_s", "--values", "0.16,0.2", "--runs", "2"},
            "--values (link.handover.time_to_trigger_s)"},
        BadSweep{
            "WeightsSumTo0_9",
            {"--param", "beta_v", "--values", "1", "--runs", "2", "--weights", "0.3,0.3,0.2,0.1"},
            "--weights"},
        BadSweep{
            "ThreeWeights",
            {"--param", "beta_v", "--values", "1", "--runs", "2", "--weights", "0.5,0.25,0.25"},
            "--weights"},
        BadSweep{"ZeroRuns", {"--param", "beta_v", "--values", "1", "--runs", "0"}, "--runs"},
        BadSweep{
            "NegativeValue", {"--param", "beta_h", "--values", "1,-2", "--runs", "2"}, "--values"},
        BadSweep{"BadPolicy",
                 {"--param", "c", "--values", "1", "--runs", "2", "--policies", "ucb,greedy"},
                 "--policies"},
        // A fixed speed outside V = {1, ..., 30} m/s, given in --policies.
        BadSweep{"FixedSpeedNotInSet",
                 {"--param", "c", "--values", "1", "--runs", "2", "--policies", "ucb,fixed:12.5"},
                 "--policies"}),
    [](const auto& test_info) { return std::string(test_info.param.name); });

}  // namespace
}  // namespace skylink::test
