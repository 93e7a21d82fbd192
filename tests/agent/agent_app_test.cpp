// skylink-agent from options to exit code (run_agent, in-process against the fake service):
// the output folder in the `skylink fly` format, fleet.csv / fleet.json, and the exit codes.
#include "skylink/agent/agent_app.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "agent_test_support.hpp"
#include "fake_service.hpp"
#include "skylink/agent/fleet_outputs.hpp"
#include "skylink/client/mission_outputs.hpp"
#include "skylink/client/output_files.hpp"
#include "skylink/common/csv.hpp"
#include "skylink/statusPubSubTypes.h"
#include "support/test_participant.hpp"
#include "support/wait_state.hpp"

namespace skylink::agent {
namespace {

namespace fs = std::filesystem;
using dds::testing::kDataTimeout;
using dds::testing::kDiscoveryTimeout;
using testing::FakeService;
using testing::FakeServiceRules;
using testing::scratch_dir;
using testing::small_scenario;

std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::set<std::string> keys_of(const nlohmann::json& j) {
  std::set<std::string> keys;
  for (const auto& [key, value] : j.items()) keys.insert(key);
  return keys;
}

// Options as a user would give them, on this test process's domain and partition.
AgentArgs args_for(const std::string& dir, const std::string& uavs) {
  const std::string config = dir + "/small.yaml";
  client::write_text_file(config, testing::kSmallScenarioYaml);
  const dds::ParticipantConfig p = dds::testing::test_participant_config("agent");
  AgentArgs a;
  a.uavs = uavs;
  a.config = config;
  a.domain = p.domain_id;
  a.qos_file = p.qos_file;
  a.partition = p.partition;
  a.out = dir + "/out";
  return a;
}

// run_agent, waiting for the fake service to match the fleet before it registers.
int run_against(FakeService& service, const AgentArgs& args) {
  return run_agent(args, [&](FleetAgent* fleet) {
    if (fleet != nullptr) {
      EXPECT_TRUE(service.wait_for_agents(1, kDiscoveryTimeout));
    }
  });
}

TEST(AgentApp, WritesSkylinkFlyOutputsAndTheFleetFiles) {
  const std::string dir = scratch_dir("outputs");
  FakeService service(small_scenario());
  AgentArgs args = args_for(dir, "1-3");
  args.seed_base = 21;
  args.learning.beta_h = 2.5;  // an override lands in the outputs and the reward
  ASSERT_EQ(run_against(service, args), kExitOk);

  // The reference: `skylink fly`'s writer on core's run of the same seed.
  Scenario scenario = small_scenario();
  scenario.learning.beta_h = 2.5;
  scenario.mission.seed = 22;
  MissionRun ref = testing::reference_run(scenario, "ucb", 22);
  ref.policy = "ucb";
  client::write_segments_csv(dir + "/reference_segments.csv", ref);
  const nlohmann::json ref_summary = client::mission_summary_json(ref, scenario);

  const std::string uav2 = args.out + "/uav-2";
  const auto segments = lines_of(uav2 + "/segments.csv");
  const auto reference = lines_of(dir + "/reference_segments.csv");
  ASSERT_EQ(segments.size(), 7U);  // header + 6 segments
  EXPECT_EQ(segments[0], reference[0]);
  // The arm and reward columns of every row are the same text: the same doubles.
  const auto header = split_csv_line(segments[0]);
  auto column = [&](const char* name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const std::size_t arm = column("arm"), reward = column("reward");
  ASSERT_LT(arm, header.size());
  ASSERT_LT(reward, header.size());
  for (std::size_t k = 1; k < segments.size(); ++k) {
    const auto got = split_csv_line(segments[k]);
    const auto want = split_csv_line(reference[k]);
    ASSERT_EQ(got.size(), header.size()) << "segment " << k - 1;
    EXPECT_EQ(got[arm], want[arm]) << "segment " << k - 1;
    EXPECT_EQ(got[reward], want[reward]) << "segment " << k - 1;
  }

  std::ifstream in(uav2 + "/summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  std::set<std::string> expected = keys_of(ref_summary);
  expected.insert("compute_s");  // `skylink fly` adds it too
  EXPECT_EQ(keys_of(summary), expected);
  EXPECT_EQ(summary["seed"], 22);
  EXPECT_EQ(summary["policy"], "ucb");
  EXPECT_EQ(summary["learning"]["beta_h"], 2.5);
  EXPECT_EQ(summary["travel_time_s"].get<double>(), ref.summary.travel_time_s);

  const auto fleet_csv = lines_of(args.out + "/fleet.csv");
  ASSERT_EQ(fleet_csv.size(), 4U);
  EXPECT_EQ(fleet_csv[0], fleet_csv_header());
  EXPECT_EQ(fleet_csv[2].rfind("2,22,ucb,done,none,0,6,6,", 0), 0U) << fleet_csv[2];
  std::ifstream fin(args.out + "/fleet.json");
  const nlohmann::json fleet = nlohmann::json::parse(fin);
  EXPECT_EQ(fleet["done"], 3);
  EXPECT_EQ(fleet["failed"], 0);
  EXPECT_EQ(fleet["uav_ids"], "1-3");
  EXPECT_TRUE(fs::exists(args.out + "/scenario.yaml"));
  EXPECT_EQ(service.commands_rejected(), 0U);
}

TEST(AgentApp, ExitCode3NamesTheUavsThatTimedOut) {
  const std::string dir = scratch_dir("timeout");
  FakeServiceRules rules;
  rules.silent = {2};
  FakeService service(small_scenario(), rules);
  AgentArgs args = args_for(dir, "1-3");
  args.timeout_s = 1.0;
  EXPECT_EQ(run_against(service, args), kExitTimedOut);
  // What finished is written; the silent UAV is in fleet.csv only.
  EXPECT_TRUE(fs::exists(args.out + "/uav-1/summary.json"));
  EXPECT_TRUE(fs::exists(args.out + "/uav-3/summary.json"));
  EXPECT_FALSE(fs::exists(args.out + "/uav-2"));
  const auto fleet_csv = lines_of(args.out + "/fleet.csv");
  ASSERT_EQ(fleet_csv.size(), 4U);
  EXPECT_EQ(fleet_csv[2].rfind("2,2,ucb,failed,timed_out,0,0,6,", 0), 0U) << fleet_csv[2];
}

TEST(AgentApp, ExitCode4WhenAUavIsRejected) {
  const std::string dir = scratch_dir("rejected");
  FakeServiceRules rules;
  rules.reject = {1};
  FakeService service(small_scenario(), rules);
  const AgentArgs args = args_for(dir, "1-2");
  EXPECT_EQ(run_against(service, args), kExitUavsFailed);
  std::ifstream in(args.out + "/fleet.json");
  const nlohmann::json fleet = nlohmann::json::parse(in);
  EXPECT_EQ(fleet["done"], 1);
  ASSERT_EQ(fleet["failed_uavs"].size(), 1U);
  EXPECT_EQ(fleet["failed_uavs"][0]["uav_id"], 1);
  EXPECT_EQ(fleet["failed_uavs"][0]["failure"], "rejected");
  EXPECT_EQ(fleet["failed_uavs"][0]["reason_code"], msg::REASON_INVALID_FIELD);
}

TEST(AgentApp, SigtermGivesExitCode143AndWritesWhatIsFinished) {
  const std::string dir = scratch_dir("sigterm");
  FakeServiceRules rules;
  rules.silent = {2};
  FakeService service(small_scenario(), rules);
  const AgentArgs args = args_for(dir, "1-2");
  std::thread stopper;
  const int code = run_agent(args, [&](FleetAgent* fleet) {
    if (fleet == nullptr) return;
    EXPECT_TRUE(service.wait_for_agents(1, kDiscoveryTimeout));
    stopper = std::thread([&service, fleet] {
      // UAV 1 done (it withdraws its registration) and UAV 2 in flight: then the signal.
      EXPECT_TRUE(service.wait_for_disposed_registrations(1, kDataTimeout));
      EXPECT_TRUE(service.wait_for_commands(7, kDataTimeout));
      fleet->stop(SIGTERM);
    });
  });
  stopper.join();
  EXPECT_EQ(code, 143);
  EXPECT_TRUE(fs::exists(args.out + "/uav-1/segments.csv"));
  EXPECT_FALSE(fs::exists(args.out + "/uav-2"));
  const auto fleet_csv = lines_of(args.out + "/fleet.csv");
  ASSERT_EQ(fleet_csv.size(), 3U);
  EXPECT_EQ(fleet_csv[2].rfind("2,2,ucb,failed,interrupted,", 0), 0U) << fleet_csv[2];
}

TEST(AgentApp, BadOptionsGiveExitCode2) {
  const std::string dir = scratch_dir("bad");
  AgentArgs args = args_for(dir, "5-1");
  args.timeout_s = -1.0;
  EXPECT_EQ(run_agent(args), kExitBadInput);
  args = args_for(dir, "1-2");
  args.policy = "fixed:7.5";  // not in V = {1, 2, ..., 30}
  EXPECT_EQ(run_agent(args), kExitBadInput);
  args = args_for(dir, "1-2");
  args.learning.c = -1.0;  // validate_scenario: c >= 0
  EXPECT_EQ(run_agent(args), kExitBadInput);
  EXPECT_FALSE(fs::exists(dir + "/out"));
}

}  // namespace
}  // namespace skylink::agent
