// `skylink fly`: one mission's segments, samples and summary, reproducible from the seed.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "cli_test_support.hpp"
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
MissionRun fly_in_process(const std::string& policy, std::uint64_t seed, bool exact = false) {
  Scenario scenario = small_cli_scenario();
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
  auto col = [&](const std::string& name) {
    const auto it = std::find(h.begin(), h.end(), name);
    EXPECT_NE(it, h.end()) << name;
    return static_cast<std::size_t>(it - h.begin());
  };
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
  EXPECT_EQ(m.handovers, last_ho_total);
  EXPECT_EQ(m.handovers, changes);
  EXPECT_FALSE(std::filesystem::exists(path("a/trajectory.png")));  // --no-plot
  EXPECT_TRUE(std::filesystem::exists(path("a/scenario.yaml")));    // the effective scenario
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
