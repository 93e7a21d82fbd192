// `skylink fly`: one mission's segments, samples and summary, reproducible from the seed.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "cli_test_support.hpp"
#include "skylink/config/load_scenario.hpp"
#include "skylink/mission/mission_runner.hpp"
#include "skylink/mission/mission_world.hpp"
#include "skylink/mission/policy_spec.hpp"

namespace skylink::test {
namespace {

class CliFly : public CliTest {
 protected:
  CliResult fly(const std::string& policy, const std::string& seed, const std::string& out,
                bool plot = false, bool exact = false) const {
    std::vector<std::string> args{"fly",    "--config", small_config(), "--policy", policy,
                                  "--seed", seed,       "--out",        file(out)};
    if (!plot) args.push_back("--no-plot");
    if (exact) args.push_back("--exact");
    return run(args);
  }
};

// The same mission flown in process, as the CLI does it: on the radio map cache (built in
// memory here, read from the disk cache by the CLI), or with --exact on the exact model.
MissionRun fly_in_process(Scenario scenario, const std::string& policy, std::uint64_t seed,
                          bool exact = false) {
  scenario.mission.seed = seed;
  scenario.radio_map.cache_dir = "none";
  const MissionWorld world(scenario);
  Mission mission = world.make_mission(seed);
  auto p =
      make_policy(parse_policy_spec(policy), mission.plan().speeds_mps, scenario.learning, seed);
  const RewardFunction reward(scenario.learning, mission.plan().speeds_mps, world.power());
  auto sampler = exact ? world.make_exact_sampler() : world.make_sampler(scenario.uav.altitude_m);
  return run_mission(mission, *p, reward, *sampler, true);
}

MissionRun fly_in_process(const std::string& policy, std::uint64_t seed, bool exact = false) {
  return fly_in_process(small_cli_scenario(), policy, seed, exact);
}

// The small scenario under the a3 handover model, tuned so that a 20-segment mission has
// every kind of event: no A3 offset and a long T_pp (handovers and ping-pongs), and a radio
// link monitor that declares failure early (radio link failures, failed handovers).
// The small scenario's text with the a3 lines after it.
const std::string kA3ScenarioYaml = std::string(kSmallScenarioYaml) + R"(radio_map:
  enabled: false
link:
  handover:
    model: a3
    a3_offset_dB: 0
    ping_pong_s: 10
    rlf: {q_out_dB: -3, q_in_dB: -1, t310_s: 0.2}
)";

Scenario a3_scenario() {
  const ScenarioLoad load = load_scenario_text(kA3ScenarioYaml);
  if (!load.scenario) throw std::runtime_error(format_errors(load.errors));
  return *load.scenario;
}

// Column index by header name; the header must hold it.
std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  EXPECT_NE(it, header.end()) << name;
  return static_cast<std::size_t>(it - header.begin());
}

void expect_samples_equal(const std::filesystem::path& samples_csv, const MissionRun& expected) {
  const auto samples = read_csv(samples_csv);
  ASSERT_EQ(samples.size(), expected.samples.size() + 1);
  for (std::size_t k = 0; k < expected.samples.size(); ++k) {
    const auto& row = samples[k + 1];
    const SampleRecord& s = expected.samples[k];
    ASSERT_EQ(row.size(), 8u);
    EXPECT_EQ(number(row[0]), s.t_s) << "sample " << k;
    EXPECT_EQ(number(row[1]), s.x_m) << "sample " << k;
    EXPECT_EQ(number(row[2]), s.y_m) << "sample " << k;
    EXPECT_EQ(number(row[3]), s.speed_mps) << "sample " << k;
    EXPECT_EQ(row[4], std::to_string(s.serving_cell)) << "sample " << k;
    EXPECT_EQ(number(row[5]), s.sinr_dB) << "sample " << k;
    EXPECT_EQ(number(row[6]), s.rate_bps) << "sample " << k;
    EXPECT_EQ(row[7], s.disconnected ? "1" : "0") << "sample " << k;
  }
}

TEST_F(CliFly, WritesSegmentsSamplesAndSummary) {
  const CliResult r = fly("ucb", "5", "a");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const MissionRun expected = fly_in_process("ucb", 5);

  const auto segments = read_csv(path("a/segments.csv"));
  ASSERT_EQ(segments.size(), 21u);  // header + one row per segment
  const std::vector<std::string>& h = segments[0];
  auto col = [&](const std::string& name) { return column(h, name); };
  // The a3 model's columns come right after ho_total, the others keep their order.
  EXPECT_EQ(col("ho_failures"), col("ho_total") + 1);
  EXPECT_EQ(col("interruption_s"), col("ho_total") + 4);
  EXPECT_EQ(col("mean_sinr_dB"), col("ho_total") + 5);
  std::uint32_t last_ho_total = 0;
  for (std::size_t k = 0; k < 20; ++k) {
    SCOPED_TRACE("segment " + std::to_string(k));
    const auto& row = segments[k + 1];
    ASSERT_EQ(row.size(), h.size());
    const SegmentResult& s = expected.segments[k];
    EXPECT_EQ(row[col("segment")], std::to_string(k));
    EXPECT_EQ(row[col("arm")], std::to_string(s.arm));
    EXPECT_EQ(number(row[col("speed_mps")]), s.speed_mps);
    EXPECT_EQ(number(row[col("duration_s")]), s.duration_s);
    EXPECT_EQ(number(row[col("energy_J")]), s.energy_J);
    EXPECT_EQ(number(row[col("rho_d")]), s.rho_d);
    EXPECT_EQ(number(row[col("reward")]), expected.rewards[k]);
    EXPECT_EQ(row[col("ho_count")], std::to_string(s.ho_count));
    EXPECT_EQ(row[col("ho_failures")], std::to_string(s.ho_failures));
    EXPECT_EQ(row[col("rlf_count")], std::to_string(s.rlf_count));
    EXPECT_EQ(row[col("ping_pongs")], std::to_string(s.ping_pongs));
    EXPECT_EQ(number(row[col("interruption_s")]), s.interruption_s);
    last_ho_total = s.ho_total;
  }

  const auto samples = read_csv(path("a/samples.csv"));
  ASSERT_EQ(samples.size(), expected.samples.size() + 1);
  EXPECT_EQ(samples[0], (std::vector<std::string>{"t_s", "x_m", "y_m", "speed_mps", "serving_cell",
                                                  "sinr_dB", "rate_bps", "disconnected"}));
  expect_samples_equal(path("a/samples.csv"), expected);
  std::uint32_t changes = 0;
  for (std::size_t k = 2; k < samples.size(); ++k) changes += samples[k][4] != samples[k - 1][4];

  const nlohmann::json j = nlohmann::json::parse(read_text(path("a/summary.json")));
  const MissionSummary& m = expected.summary;
  EXPECT_EQ(j.at("policy").get<std::string>(), "ucb");
  EXPECT_EQ(j.at("seed").get<std::uint64_t>(), 5u);
  EXPECT_EQ(j.at("segments").get<std::size_t>(), 20u);
  EXPECT_NEAR(j.at("distance_m").get<double>(), 1000.0, 1e-9);
  EXPECT_EQ(j.at("travel_time_s").get<double>(), m.travel_time_s);
  EXPECT_EQ(j.at("energy_J").get<double>(), m.energy_J);
  EXPECT_EQ(j.at("mean_power_W").get<double>(), m.mean_power_W);
  EXPECT_EQ(j.at("disconnected_s").get<double>(), m.disconnected_s);
  EXPECT_EQ(j.at("ho_rate_per_s").get<double>(), m.ho_rate_per_s);
  EXPECT_EQ(j.at("ho_rate_per_km").get<double>(), m.ho_rate_per_km);
  EXPECT_EQ(j.at("mean_speed_mps").get<double>(), m.mean_speed_mps);
  EXPECT_EQ(j.at("altitude_m").get<double>(), 150.0);
  EXPECT_EQ(j.at("learning").at("beta_v").get<double>(), 1.0);
  EXPECT_EQ(j.at("handovers").get<std::uint32_t>(), m.handovers);
  // The ideal model (the default) has none of the a3 model's events.
  EXPECT_EQ(j.at("ho_failures").get<std::uint32_t>(), 0u);
  EXPECT_EQ(j.at("rlfs").get<std::uint32_t>(), 0u);
  EXPECT_EQ(j.at("ping_pongs").get<std::uint32_t>(), 0u);
  EXPECT_EQ(j.at("interruption_s").get<double>(), 0.0);
  EXPECT_EQ(m.handovers, last_ho_total);
  EXPECT_EQ(m.handovers, changes);
  EXPECT_FALSE(std::filesystem::exists(path("a/trajectory.png")));  // --no-plot
  EXPECT_TRUE(std::filesystem::exists(path("a/scenario.yaml")));    // the effective scenario
}

TEST_F(CliFly, A3ModelEventsPerSegmentAddUpToTheSummary) {
  const std::string config = write("a3.yaml", kA3ScenarioYaml);
  const CliResult r = run({"fly", "--config", config, "--policy", "ucb", "--seed", "6", "--out",
                           file("a3"), "--no-plot"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const MissionRun expected = fly_in_process(a3_scenario(), "ucb", 6);

  const auto segments = read_csv(path("a3/segments.csv"));
  ASSERT_EQ(segments.size(), 21u);
  const std::vector<std::string>& h = segments[0];
  std::uint64_t failures = 0, rlfs = 0, ping_pongs = 0;
  double interruption_s = 0.0;
  for (std::size_t k = 0; k < 20; ++k) {
    SCOPED_TRACE("segment " + std::to_string(k));
    const auto& row = segments[k + 1];
    ASSERT_EQ(row.size(), h.size());
    const SegmentResult& s = expected.segments[k];
    EXPECT_EQ(row[column(h, "ho_failures")], std::to_string(s.ho_failures));
    EXPECT_EQ(row[column(h, "rlf_count")], std::to_string(s.rlf_count));
    EXPECT_EQ(row[column(h, "ping_pongs")], std::to_string(s.ping_pongs));
    EXPECT_EQ(number(row[column(h, "interruption_s")]), s.interruption_s);
    failures += std::stoul(row[column(h, "ho_failures")]);
    rlfs += std::stoul(row[column(h, "rlf_count")]);
    ping_pongs += std::stoul(row[column(h, "ping_pongs")]);
    interruption_s += number(row[column(h, "interruption_s")]);
  }
  // The scenario provokes every kind of event; without them the sums below prove nothing.
  EXPECT_GT(failures, 0u);
  EXPECT_GT(rlfs, 0u);
  EXPECT_GT(ping_pongs, 0u);
  EXPECT_GT(interruption_s, 0.0);

  const nlohmann::json j = nlohmann::json::parse(read_text(path("a3/summary.json")));
  EXPECT_EQ(j.at("ho_failures").get<std::uint64_t>(), failures);
  EXPECT_EQ(j.at("rlfs").get<std::uint64_t>(), rlfs);
  EXPECT_EQ(j.at("ping_pongs").get<std::uint64_t>(), ping_pongs);
  // Within 1e-9 relative: the total is the segments' sum, in whatever order core adds them.
  EXPECT_NEAR(j.at("interruption_s").get<double>(), interruption_s, 1e-9 * interruption_s);
  EXPECT_EQ(j.at("ho_failures").get<std::uint32_t>(), expected.summary.ho_failures);
  EXPECT_EQ(j.at("interruption_s").get<double>(), expected.summary.interruption_s);
}

TEST_F(CliFly, ExactFlagFliesTheExactModel) {
  const CliResult r = fly("random", "6", "a", false, true);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_samples_equal(path("a/samples.csv"), fly_in_process("random", 6, true));
}

TEST_F(CliFly, SameSeedGivesByteIdenticalFiles) {
  // The second run reads the radio map the first one left in the disk cache.
  ASSERT_EQ(fly("thompson", "8", "a").exit_code, 0);
  ASSERT_EQ(fly("thompson", "8", "b").exit_code, 0);
  ASSERT_EQ(fly("thompson", "9", "c").exit_code, 0);
  for (const char* name : {"segments.csv", "samples.csv"}) {
    SCOPED_TRACE(name);
    const std::string a = read_text(path("a") / name);
    EXPECT_FALSE(a.empty());
    EXPECT_EQ(a, read_text(path("b") / name));
    EXPECT_NE(a, read_text(path("c") / name));  // another seed, another path
  }
  EXPECT_TRUE(std::filesystem::exists(path("cache/skylink")));
}

TEST_F(CliFly, DrawsTheTrajectory) {
  const CliResult r = fly("random", "3", "a", true);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(is_png(path("a/trajectory.png")));
}

TEST_F(CliFly, BadPolicyExitsTwoNamingTheOption) {
  for (const char* bad : {"bogus", "fixed:12.5", "fixed:x"}) {
    SCOPED_TRACE(bad);
    const CliResult r = fly(bad, "1", "a");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("--policy"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(bad), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace skylink::test
