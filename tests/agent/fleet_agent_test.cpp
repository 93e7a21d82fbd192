// The agent host over DDS against the fake service of this folder: lock-step missions equal
// core's run_mission, failures end only their UAV, and each agent process gets only its own
// UAVs' samples.
#include "skylink/agent/fleet_agent.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <thread>

#include "agent_test_support.hpp"
#include "fake_service.hpp"
#include "skylink/agent/uav_ids.hpp"
#include "support/test_participant.hpp"
#include "support/test_reader.hpp"
#include "support/wait_state.hpp"

namespace skylink::agent {
namespace {

using dds::testing::kDataTimeout;
using dds::testing::kDiscoveryTimeout;
using testing::FakeService;
using testing::FakeServiceRules;
using testing::reference_run;
using testing::small_scenario;

FleetConfig fleet_config(const std::string& uavs, std::uint64_t seed_base, double timeout_s = 60) {
  FleetConfig c;
  c.uav_ids = parse_uav_ids(uavs);
  c.seed_base = seed_base;
  c.participant = dds::testing::test_participant_config("agent_" + uavs);
  c.timeout_s = timeout_s;
  return c;
}

const UavResult& result_of(const std::vector<UavResult>& results, std::uint32_t uav) {
  for (const UavResult& r : results) {
    if (r.uav_id == uav) return r;
  }
  throw std::out_of_range("no UAV " + std::to_string(uav));
}

// Every segment's arm, reward and nbar_H, and the summary, equal core's run_mission.
void expect_equals_core(const UavResult& r, const Scenario& scenario, const std::string& policy) {
  SCOPED_TRACE("uav " + std::to_string(r.uav_id) + " seed " + std::to_string(r.rd_seed));
  ASSERT_EQ(r.state, UavState::done) << r.failure.reason;
  const MissionRun ref = reference_run(scenario, policy, r.rd_seed);
  ASSERT_EQ(r.run.segments.size(), ref.segments.size());
  for (std::size_t k = 0; k < ref.segments.size(); ++k) {
    EXPECT_EQ(r.run.segments[k].arm, ref.segments[k].arm) << "segment " << k;
    EXPECT_EQ(r.run.rewards[k], ref.rewards[k]) << "segment " << k;
    EXPECT_EQ(r.run.mean_handovers[k], ref.mean_handovers[k]) << "segment " << k;
    EXPECT_EQ(r.run.segments[k].duration_s, ref.segments[k].duration_s) << "segment " << k;
    EXPECT_EQ(r.run.segments[k].mean_power_W, ref.segments[k].mean_power_W) << "segment " << k;
    EXPECT_EQ(r.run.segments[k].rho_d, ref.segments[k].rho_d) << "segment " << k;
    EXPECT_EQ(r.run.segments[k].mean_sinr_dB, ref.segments[k].mean_sinr_dB) << "segment " << k;
  }
  EXPECT_EQ(r.run.summary.travel_time_s, ref.summary.travel_time_s);
  EXPECT_EQ(r.run.summary.mean_power_W, ref.summary.mean_power_W);
  EXPECT_EQ(r.run.summary.ho_rate_per_s, ref.summary.ho_rate_per_s);
  EXPECT_DOUBLE_EQ(r.run.summary.disconnected_s, ref.summary.disconnected_s);
}

class FleetEquivalence : public ::testing::TestWithParam<std::string> {};

TEST_P(FleetEquivalence, LockstepMissionsEqualCoreRunMission) {
  const Scenario scenario = small_scenario();
  FakeService service(scenario);
  const AgentProfile profile = make_agent_profile(scenario, parse_policy_spec(GetParam()));
  FleetAgent fleet(profile, fleet_config("1-4", 11));
  ASSERT_TRUE(service.wait_for_agents(1, kDiscoveryTimeout));
  fleet.start();
  const FleetOutcome outcome = fleet.run();

  EXPECT_FALSE(outcome.interrupted);
  EXPECT_EQ(outcome.done, parse_uav_ids("1-4"));
  EXPECT_TRUE(outcome.failed.empty());
  const auto results = fleet.results();
  for (const UavResult& r : results) {
    EXPECT_EQ(r.rd_seed, 11 + (r.uav_id - 1));  // the seed rule
    expect_equals_core(r, scenario, GetParam());
  }
  // Every command was in order and feasible: the service rejected none.
  EXPECT_EQ(service.commands_rejected(), 0U);
  EXPECT_EQ(service.kpis_written(), 4U * 6U);
  EXPECT_EQ(fleet.counters().commands, 4U * 6U);
  // Done UAVs withdraw their registrations.
  EXPECT_TRUE(service.wait_for_disposed_registrations(4, kDataTimeout));
  EXPECT_EQ(fleet.progress().done, 4U);
}

INSTANTIATE_TEST_SUITE_P(Policies, FleetEquivalence, ::testing::Values("ucb", "random", "thompson"),
                         [](const auto& param_info) { return param_info.param; });

TEST(FleetAgent, RejectedRegistrationFailsThatUavWhileTheOthersFinish) {
  const Scenario scenario = small_scenario();
  FakeServiceRules rules;
  rules.reject = {2};
  FakeService service(scenario, rules);
  const AgentProfile profile = make_agent_profile(scenario, parse_policy_spec("ucb"));
  FleetAgent fleet(profile, fleet_config("1-3", 1));
  ASSERT_TRUE(service.wait_for_agents(1, kDiscoveryTimeout));
  fleet.start();
  const FleetOutcome outcome = fleet.run();

  EXPECT_EQ(outcome.done, parse_uav_ids("1,3"));
  EXPECT_EQ(outcome.failed, parse_uav_ids("2"));
  EXPECT_TRUE(outcome.timed_out.empty());
  const auto results = fleet.results();
  const UavResult& rejected = result_of(results, 2);
  EXPECT_EQ(rejected.failure.kind, FailureKind::rejected);
  EXPECT_EQ(rejected.failure.reason_code, msg::REASON_INVALID_FIELD);
  EXPECT_NE(rejected.failure.reason.find("uav.altitude_m"), std::string::npos);
  EXPECT_EQ(rejected.run.segments.size(), 0U);
  expect_equals_core(result_of(results, 1), scenario, "ucb");
  expect_equals_core(result_of(results, 3), scenario, "ucb");
}

TEST(FleetAgent, ExpiredStatusEndsTheUav) {
  const Scenario scenario = small_scenario();
  FakeServiceRules rules;
  rules.expire_at = {{3, 2}};  // UAV 3 expires when it commands segment 2
  FakeService service(scenario, rules);
  const AgentProfile profile = make_agent_profile(scenario, parse_policy_spec("ucb"));
  FleetAgent fleet(profile, fleet_config("1-3", 1));
  ASSERT_TRUE(service.wait_for_agents(1, kDiscoveryTimeout));
  fleet.start();
  const FleetOutcome outcome = fleet.run();

  EXPECT_EQ(outcome.done, parse_uav_ids("1-2"));
  EXPECT_EQ(outcome.failed, parse_uav_ids("3"));
  const UavResult& expired = result_of(fleet.results(), 3);
  EXPECT_EQ(expired.failure.kind, FailureKind::expired);
  EXPECT_EQ(expired.state, UavState::failed);
  EXPECT_EQ(expired.run.segments.size(), 2U);  // segments 0 and 1 flown
}

TEST(FleetAgent, AServiceThatLetsTheUavGoAndTakesItAgainRestartsTheMission) {
  const Scenario scenario = small_scenario();
  FakeServiceRules rules;
  rules.restart_at = {{2, 3}};  // UAV 2: instances disposed at segment 3, then accepted again
  FakeService service(scenario, rules);
  const AgentProfile profile = make_agent_profile(scenario, parse_policy_spec("ucb"));
  FleetAgent fleet(profile, fleet_config("1-2", 1));
  ASSERT_TRUE(service.wait_for_agents(1, kDiscoveryTimeout));
  fleet.start();
  const FleetOutcome outcome = fleet.run();

  EXPECT_EQ(outcome.done, parse_uav_ids("1-2"));
  // The second flight starts from segment 0 with a fresh policy: the offline mission again.
  const auto results = fleet.results();
  expect_equals_core(result_of(results, 2), scenario, "ucb");
  expect_equals_core(result_of(results, 1), scenario, "ucb");
  EXPECT_EQ(fleet.counters().commands, 6U + 4U + 6U);  // UAV 1, then UAV 2's two flights
  EXPECT_EQ(service.commands_rejected(), 0U);
}

// With its commands kept (--keep-commands) the flight goes on where it was: the new service
// flew the commands again.
TEST(FleetAgent, WithKeptCommandsATakenOverFlightResumes) {
  const Scenario scenario = small_scenario();
  FakeServiceRules rules;
  rules.restart_at = {{2, 3}};
  rules.resume = true;
  FakeService service(scenario, rules);
  const AgentProfile profile = make_agent_profile(scenario, parse_policy_spec("ucb"));
  FleetConfig config = fleet_config("1-2", 1);
  config.participant.overrides.command_history = scenario.mission.segments;
  FleetAgent fleet(profile, config);
  ASSERT_TRUE(service.wait_for_agents(1, kDiscoveryTimeout));
  fleet.start();
  const FleetOutcome outcome = fleet.run();

  EXPECT_EQ(outcome.done, parse_uav_ids("1-2"));
  const auto results = fleet.results();
  expect_equals_core(result_of(results, 2), scenario, "ucb");
  expect_equals_core(result_of(results, 1), scenario, "ucb");
  EXPECT_EQ(result_of(results, 2).resumes, 1U);
  EXPECT_EQ(fleet.counters().commands, 6U + 6U);  // no command written twice
  EXPECT_EQ(service.commands_rejected(), 0U);
}

TEST(FleetAgent, AKpiStreamThatStopsEndsTheUavAfterTheTimeout) {
  const Scenario scenario = small_scenario();
  FakeServiceRules rules;
  rules.silent = {1};
  FakeService service(scenario, rules);
  const AgentProfile profile = make_agent_profile(scenario, parse_policy_spec("ucb"));
  FleetAgent fleet(profile, fleet_config("1-2", 1, 1.0));
  ASSERT_TRUE(service.wait_for_agents(1, kDiscoveryTimeout));
  fleet.start();
  const FleetOutcome outcome = fleet.run();

  EXPECT_EQ(outcome.done, parse_uav_ids("2"));
  EXPECT_EQ(outcome.timed_out, parse_uav_ids("1"));
  const UavResult& silent = result_of(fleet.results(), 1);
  EXPECT_EQ(silent.failure.kind, FailureKind::timed_out);
  EXPECT_NE(silent.failure.reason.find("a KPI (of segment 0)"), std::string::npos)
      << silent.failure.reason;
}

// The service's registration reader can match our writer after our writer matched it; a
// registration written in between reaches the service only with the writer's history, after a
// copy a stranger made of it. The agent writes once the service said hello (status.idl).
TEST(FleetAgent, RegistrationsWaitForTheServicesHello) {
  const Scenario scenario = small_scenario();
  FakeServiceRules rules;
  rules.hello_delay = std::chrono::milliseconds(700);
  FakeService service(scenario, rules);
  const AgentProfile profile = make_agent_profile(scenario, parse_policy_spec("ucb"));
  FleetAgent fleet(profile, fleet_config("1-2", 1));
  ASSERT_TRUE(service.wait_for_agents(1, kDiscoveryTimeout));
  fleet.start();
  const FleetOutcome outcome = fleet.run();
  EXPECT_EQ(outcome.done, parse_uav_ids("1-2"));
  const auto hello = service.first_hello_at();
  const auto registration = service.first_registration_at();
  ASSERT_TRUE(hello.has_value());
  ASSERT_TRUE(registration.has_value());
  EXPECT_GT(*registration, *hello);
  EXPECT_EQ(fleet.counters().hellos, 1U);
  EXPECT_EQ(fleet.counters().status_samples, 2U);  // the hello is no UAV's status
}

// A service that says no hello (an older one) is waited for at most hello_timeout_s.
TEST(FleetAgent, WithoutAHelloTheAgentRegistersAfterTheHelloTimeout) {
  const Scenario scenario = small_scenario();
  FakeServiceRules rules;
  rules.hello = false;
  FakeService service(scenario, rules);
  const AgentProfile profile = make_agent_profile(scenario, parse_policy_spec("ucb"));
  FleetConfig config = fleet_config("1-2", 1);
  config.hello_timeout_s = 0.3;
  FleetAgent fleet(profile, config);
  ASSERT_TRUE(service.wait_for_agents(1, kDiscoveryTimeout));
  const auto started = std::chrono::steady_clock::now();
  fleet.start();
  const FleetOutcome outcome = fleet.run();
  EXPECT_EQ(outcome.done, parse_uav_ids("1-2"));
  ASSERT_TRUE(service.first_registration_at().has_value());
  EXPECT_GE(*service.first_registration_at() - started, std::chrono::milliseconds(300));
  EXPECT_EQ(fleet.counters().hellos, 0U);
}

TEST(FleetAgent, WithoutAServiceEveryUavTimesOutWaitingForItsStatus) {
  const Scenario scenario = small_scenario();
  const AgentProfile profile = make_agent_profile(scenario, parse_policy_spec("ucb"));
  FleetAgent fleet(profile, fleet_config("1-2", 1, 0.5));
  fleet.start();
  const FleetOutcome outcome = fleet.run();
  EXPECT_EQ(outcome.timed_out, parse_uav_ids("1-2"));
  EXPECT_NE(result_of(fleet.results(), 2).failure.reason.find("its RegistrationStatus"),
            std::string::npos);
}

TEST(FleetAgent, StopEndsTheUnfinishedUavsAsInterrupted) {
  const Scenario scenario = small_scenario();
  FakeServiceRules rules;
  rules.silent = {1, 2};
  FakeService service(scenario, rules);
  const AgentProfile profile = make_agent_profile(scenario, parse_policy_spec("ucb"));
  FleetAgent fleet(profile, fleet_config("1-2", 1));
  ASSERT_TRUE(service.wait_for_agents(1, kDiscoveryTimeout));
  fleet.start();
  std::thread stopper([&] {
    // Both segment-0 commands arrived: the UAVs are in flight, then SIGTERM.
    EXPECT_TRUE(service.wait_for_commands(2, kDataTimeout));
    fleet.stop(SIGTERM);
  });
  const FleetOutcome outcome = fleet.run();
  stopper.join();
  EXPECT_TRUE(outcome.interrupted);
  EXPECT_EQ(outcome.signal, SIGTERM);
  EXPECT_EQ(outcome.failed, parse_uav_ids("1-2"));
  EXPECT_EQ(result_of(fleet.results(), 1).failure.kind, FailureKind::interrupted);
}

// Two agent processes' worth of agents on interleaved id lists (so a bounding range would
// overlap): each reader is delivered exactly its own UAVs' KPIs and statuses.
TEST(FleetAgent, EachAgentProcessReceivesOnlyItsOwnUavsSamples) {
  const Scenario scenario = small_scenario();
  FakeService service(scenario);
  auto observer = dds::testing::make_test_participant("observer");
  dds::testing::TestReader<msg::LinkKpi> all_kpis(*observer);  // unfiltered: what was sent
  all_kpis.init();

  // The main job's shape: a learner and a benchmark group flying the same seeds.
  const AgentProfile ucb = make_agent_profile(scenario, parse_policy_spec("ucb"));
  const AgentProfile random = make_agent_profile(scenario, parse_policy_spec("random"));
  FleetAgent learner(ucb, fleet_config("1-3,7", 5));
  FleetAgent benchmark(random, fleet_config("4-6,8", 5));
  ASSERT_TRUE(service.wait_for_agents(2, kDiscoveryTimeout, 3));  // + the observer's reader
  ASSERT_TRUE(all_kpis.wait_discovery(1));
  learner.start();
  benchmark.start();
  std::thread other([&] { EXPECT_EQ(benchmark.run().done.size(), 4U); });
  EXPECT_EQ(learner.run().done.size(), 4U);
  other.join();

  EXPECT_EQ(all_kpis.block_for(8 * 6).size(), 8U * 6U);
  for (FleetAgent* fleet : {&learner, &benchmark}) {
    const FleetCounters c = fleet->counters();
    EXPECT_EQ(c.kpi_samples, 4U * 6U);
    EXPECT_EQ(c.kpi_foreign, 0U);
    EXPECT_EQ(c.status_samples, 4U);
    EXPECT_EQ(c.status_foreign, 0U);
  }
  // Same seeds, both to core's numbers: UAV 1 (ucb) and UAV 4 (random) fly seed 5.
  const auto l = learner.results();
  const auto b = benchmark.results();
  EXPECT_EQ(result_of(l, 7).rd_seed, 5U + (7U - 1U));  // seed_base + (id - first id)
  EXPECT_EQ(result_of(b, 8).rd_seed, 5U + (8U - 4U));
  for (const UavResult& r : l) expect_equals_core(r, scenario, "ucb");
  for (const UavResult& r : b) expect_equals_core(r, scenario, "random");
  EXPECT_EQ(result_of(l, 1).run.summary.distance_m, result_of(b, 4).run.summary.distance_m);
}

}  // namespace
}  // namespace skylink::agent
