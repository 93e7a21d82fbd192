// The fleet report: fleets read back from skylink-agent output folders, matched by rd_seed,
// mean PIs and f (core's mean_indicators and objective_f).
#include "skylink/agent/fleet_report.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "agent_test_support.hpp"
#include "skylink/agent/fleet_outputs.hpp"
#include "skylink/common/field_error.hpp"

namespace skylink::agent {
namespace {

namespace fs = std::filesystem;
using testing::scratch_dir;
using testing::small_scenario;

struct Pis {
  std::uint64_t seed;
  double t_s, p_W, td_s, rh_per_s;
};

UavResult done_uav(std::uint32_t id, const Pis& pis, const std::string& policy) {
  UavResult r;
  r.uav_id = id;
  r.rd_seed = pis.seed;
  r.state = UavState::done;
  r.run.policy = policy;
  r.run.seed = pis.seed;
  r.run.summary.segments = 6;
  r.run.summary.travel_time_s = pis.t_s;
  r.run.summary.mean_power_W = pis.p_W;
  r.run.summary.disconnected_s = pis.td_s;
  r.run.summary.ho_rate_per_s = pis.rh_per_s;
  r.segments_planned = 6;
  return r;
}

// A folder as skylink-agent writes it; one extra failed UAV that the report must not read.
std::string write_fleet(const std::string& dir, const std::string& policy,
                        const std::vector<Pis>& uavs) {
  const Scenario scenario = small_scenario();
  const AgentProfile profile = make_agent_profile(scenario, parse_policy_spec(policy));
  FleetConfig config;
  std::vector<UavResult> results;
  std::uint32_t id = 1;
  for (const Pis& p : uavs) {
    config.uav_ids.push_back(id);
    results.push_back(done_uav(id++, p, policy));
  }
  UavResult failed = done_uav(id, {999, 1, 1, 1, 1}, policy);
  failed.state = UavState::failed;
  failed.failure = {FailureKind::expired, 6, "test"};
  config.uav_ids.push_back(id);
  results.push_back(failed);
  write_fleet_outputs(dir, results, profile, config);
  return dir;
}

class FleetReport : public ::testing::Test {
 protected:
  std::string dir = scratch_dir("report");
  // Seeds 2 and 3 are common; 1 is learner-only, 4 benchmark-only.
  std::string learner =
      write_fleet(dir + "/ucb", "ucb",
                  {{1, 500, 500, 500, 5}, {2, 100, 150, 10, 0.02}, {3, 200, 170, 0, 0.04}});
  std::string benchmark =
      write_fleet(dir + "/random", "random",
                  {{2, 150, 160, 20, 0.03}, {3, 250, 180, 10, 0.05}, {4, 1, 1, 1, 1}});
};

TEST_F(FleetReport, MatchesBySeedAndComputesMeansAndF) {
  const FleetRuns l = read_fleet_runs(learner);
  const FleetRuns b = read_fleet_runs(benchmark);
  EXPECT_EQ(l.by_seed.size(), 3U);  // the failed UAV wrote no uav-<id> folder
  EXPECT_EQ(l.policy, "ucb");
  const FleetComparison c = compare_fleets(l, b, {0.25, 0.25, 0.25, 0.25});
  EXPECT_EQ(c.matched, 2U);
  EXPECT_EQ(c.learner_only, 1U);
  EXPECT_EQ(c.benchmark_only, 1U);
  // By hand over seeds 2 and 3: learner (150 s, 160 W, 5 s, 0.03/s), benchmark
  // (200 s, 170 W, 15 s, 0.04/s).
  EXPECT_DOUBLE_EQ(c.learner.travel_time_s, 150.0);
  EXPECT_DOUBLE_EQ(c.learner.mean_power_W, 160.0);
  EXPECT_DOUBLE_EQ(c.learner.disconnected_s, 5.0);
  EXPECT_DOUBLE_EQ(c.learner.ho_rate_per_s, 0.03);
  EXPECT_DOUBLE_EQ(c.benchmark.travel_time_s, 200.0);
  EXPECT_DOUBLE_EQ(c.benchmark.ho_rate_per_s, 0.04);
  // Ratios 0.75, 16/17, 1/3, 0.75; f = (0.75 + 16/17 + 1/3 + 0.75) / 4 = 0.6936274509803921.
  EXPECT_DOUBLE_EQ(c.ratios[1], 16.0 / 17.0);
  EXPECT_DOUBLE_EQ(c.ratios[2], 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(c.f, 0.6936274509803921);
  // Weights (1, 0, 0, 0): f is the time ratio alone.
  EXPECT_DOUBLE_EQ(compare_fleets(l, b, {1, 0, 0, 0}).f, 0.75);
  // The benchmark against itself: f = 1.
  EXPECT_DOUBLE_EQ(compare_fleets(b, b, {0.25, 0.25, 0.25, 0.25}).f, 1.0);
}

TEST_F(FleetReport, ReportsFormatAndPlot) {
  const FleetComparison c = compare_fleets(read_fleet_runs(learner), read_fleet_runs(benchmark),
                                           {0.25, 0.25, 0.25, 0.25});
  const std::string text = format_comparison(c);
  EXPECT_NE(text.find("learner ucb against benchmark random on 2 common trajectories"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("f = 0.6936"), std::string::npos) << text;
  EXPECT_EQ(comparison_json(c)["f"].get<double>(), c.f);
  write_comparison_csv(dir + "/fleet_report.csv", c);
  EXPECT_TRUE(fs::exists(dir + "/fleet_report.csv"));
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  ASSERT_TRUE(plot_comparison(c, dir));
  EXPECT_GT(fs::file_size(dir + "/fleet_report.png"), 0U);
}

TEST_F(FleetReport, NoCommonSeedIsAnError) {
  const std::string other = write_fleet(dir + "/other", "random", {{77, 1, 1, 1, 1}});
  EXPECT_THROW(compare_fleets(read_fleet_runs(learner), read_fleet_runs(other), {1, 0, 0, 0}),
               std::runtime_error);
  EXPECT_THROW(read_fleet_runs(dir + "/missing"), std::runtime_error);
}

TEST(FleetReportWeights, ParsesFourNonNegativeWeights) {
  const auto w = parse_weights("0.4, 0.2,0.2,0.2", "--weights");
  EXPECT_EQ(w[0], 0.4);
  EXPECT_EQ(w[3], 0.2);
  for (const char* bad : {"", "1,2,3", "1,2,3,4,5", "a,0,0,0", "-1,1,1,1", "0,0,0,0", "inf,0,0,0",
                          "1,1,1,1", "0.25,0.25,0.25,0.2"}) {
    SCOPED_TRACE(bad);
    EXPECT_THROW(parse_weights(bad, "--weights"), InputError);
  }
}

// As `skylink sweep --weights` (validate_sweep): refused, not normalised, in the same words.
TEST(FleetReportWeights, WeightsNotSummingToOneAreRefusedAsSweepRefusesThem) {
  const auto message = [](const std::string& text) {
    try {
      parse_weights(text, "--weights");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("1,1,1,1"), "--weights: got sum 4, allowed four weights summing to 1");
  EXPECT_EQ(message("0.5,0.5,0.5,-0.5"), "--weights: got -0.5, allowed each >= 0");
  EXPECT_EQ(message("1,2,3"), "--weights: got 3 values, allowed 4 values a1,a2,a3,a4");
  EXPECT_EQ(message("0.7,0.1,0.1,0.1"), "accepted");  // 1 up to rounding
}

}  // namespace
}  // namespace skylink::agent
