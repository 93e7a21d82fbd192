// The service's lifecycle: states and their order, a bad configuration, deactivation that
// disposes everything, and a restart on the same domain that serves a live agent again from
// its TRANSIENT_LOCAL registration: the UAV's mission restarts at segment 0.
#include <gtest/gtest.h>

#include <stdexcept>

#include "mission_reference.hpp"
#include "service_fixture.hpp"
#include "test_agent.hpp"

namespace skylink::netsvc::testing {
namespace {

TEST(NetsvcLifecycle, StatesInOrder) {
  NetworkService service(test_config());
  EXPECT_EQ(service.lifecycle(), Lifecycle::unconfigured);
  EXPECT_THROW(service.activate(), std::logic_error);
  EXPECT_THROW(service.deactivate(), std::logic_error);
  service.configure();
  EXPECT_EQ(service.lifecycle(), Lifecycle::inactive);
  EXPECT_THROW(service.configure(), std::logic_error);
  EXPECT_THROW(service.stop_accepting(), std::logic_error);
  service.activate();
  EXPECT_EQ(service.lifecycle(), Lifecycle::active);
  EXPECT_THROW(service.activate(), std::logic_error);
  service.deactivate();
  EXPECT_EQ(service.lifecycle(), Lifecycle::inactive);
  service.activate();
  EXPECT_EQ(service.lifecycle(), Lifecycle::active);
  service.shutdown();  // deactivates first
  EXPECT_EQ(service.lifecycle(), Lifecycle::finalized);
  service.shutdown();  // idempotent
  EXPECT_THROW(service.configure(), std::logic_error);
}

TEST(NetsvcLifecycle, BadConfigurationIsRefusedAtConfigure) {
  NetsvcConfig config = test_config();
  config.service.max_uavs = 0;
  config.scenario.uav.altitude_m = 400.0;
  NetworkService service(config);
  try {
    service.configure();
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string text = e.what();
    EXPECT_NE(text.find("service.max_uavs"), std::string::npos) << text;
    EXPECT_NE(text.find("uav.altitude_m"), std::string::npos) << text;
  }
  EXPECT_EQ(service.lifecycle(), Lifecycle::unconfigured);
}

TEST(NetsvcLifecycle, AMetricsPortInUseFailsConfigureAndRollsBack) {
  NetsvcConfig config = test_config();
  config.service.metrics_listen = "127.0.0.1:0";  // any free port
  NetworkService first(config);
  first.configure();
  const int port = first.metrics_port();
  ASSERT_GT(port, 0);
  const std::string address = "127.0.0.1:" + std::to_string(port);
  config.service.metrics_listen = address;
  {
    NetworkService second(config);
    try {
      second.configure();
      FAIL() << "expected the port in use to be refused";
    } catch (const std::runtime_error& e) {
      const std::string text = e.what();
      EXPECT_NE(text.find("service.metrics_listen: cannot listen on " + address), std::string::npos)
          << text;
    }
    EXPECT_EQ(second.lifecycle(), Lifecycle::unconfigured);
  }
  first.shutdown();  // frees the port: a service on it now starts
  NetworkService third(config);
  third.configure();
  EXPECT_EQ(third.metrics_port(), port);
}

TEST(NetsvcLifecycle, DeactivateDisposesAndReactivateServesAgain) {
  const Scenario scenario = small_scenario();
  NetsvcConfig config = test_config(scenario);
  config.service.resume = true;
  NetworkService service(config);
  service.configure();
  service.activate();
  TestAgent agent("agent", keep_commands());
  ASSERT_TRUE(agent.wait_matched());
  PilotSpec spec{scenario};
  spec.hold_before = 3;
  agent.fly(registration_for(scenario, 1, 8), spec);
  ASSERT_TRUE(agent.wait_held(1, kWait));
  service.deactivate();
  EXPECT_TRUE(agent.wait_status_disposed(1, kWait));
  EXPECT_EQ(service.uav_state(1), std::nullopt);

  // New readers: the agent's registration and commands are delivered again
  // (TRANSIENT_LOCAL), and the flight goes on from segment 3.
  service.activate();
  ASSERT_TRUE(agent.wait_done(1, kWait));
  const auto flights = agent.flights(1);
  ASSERT_EQ(flights.size(), 1u);
  ASSERT_EQ(flights[0].kpis.size(), 6u);
  for (std::uint32_t k = 0; k < 6; ++k) EXPECT_EQ(flights[0].kpis[k].segment_index(), k);
  EXPECT_GE(service.stats().commands_replayed, 2u);  // segment 0 may come after admission
}

TEST(NetsvcLifecycle, RestartedServiceResumesTheLiveAgentsFlight) {
  const Scenario scenario = small_scenario();
  NetsvcConfig config = test_config(scenario);
  config.service.resume = true;
  TestAgent agent("agent", keep_commands());
  PilotSpec spec{scenario};
  spec.hold_before = 2;
  const PolicySpec ucb = spec.policy;

  auto first = start_service(config);
  ASSERT_TRUE(agent.wait_matched());
  agent.fly(registration_for(scenario, 3, 9), spec);
  ASSERT_TRUE(agent.wait_held(3, kWait));
  const dds::WriterGuid first_guid = first->participant_guid();
  first->deactivate();
  first->shutdown();
  first.reset();
  EXPECT_TRUE(agent.wait_status_disposed(3, kWait));

  // A new service on the same domain: nothing is written again, the durable registration and
  // command history reach it, and it answers.
  auto second = start_service(config);
  ASSERT_TRUE(agent.wait_done(3, kWait));
  const auto accepted = agent.wait_status(3, [&](const StatusEvent& e) {
    return e.valid && e.status.accepted() &&
           dds::same_participant(e.writer, second->participant_guid());
  });
  ASSERT_TRUE(accepted.has_value());
  EXPECT_FALSE(dds::same_participant(first_guid, second->participant_guid()));
  const ServiceStats stats = second->stats();
  EXPECT_EQ(stats.registrations_received, 1u);
  EXPECT_EQ(stats.registrations_accepted, 1u);

  // The flight went on at segment 2, and it is exactly the offline mission.
  EXPECT_GE(stats.commands_replayed, 1u);  // segment 0 may come after admission
  const auto flights = agent.flights(3);
  ASSERT_EQ(flights.size(), 1u);
  ASSERT_TRUE(flights[0].done);
  const ReferenceRun reference = reference_run(scenario, 3, 9, ucb);
  ASSERT_EQ(flights[0].kpis.size(), reference.kpis.size());
  for (std::size_t k = 0; k < reference.kpis.size(); ++k) {
    expect_same_kpi(flights[0].kpis[k], reference.kpis[k]);
  }
}

// A restarted service refuses a history it cannot fly, over DDS: the agent's writer kept only
// its last 2 commands, so the replay starts at segment 2. The flight ends with
// REASON_RESUME_CONFLICT, whose reason names the missing commands and how far the flight was
// flown; nothing is guessed (FleetStoreResumeTest has every conflict).
TEST(NetsvcLifecycle, ARestartedServiceRefusesAHistoryWithoutItsFirstCommands) {
  const Scenario scenario = small_scenario();
  NetsvcConfig config = test_config(scenario);
  config.service.resume = true;
  TestAgent agent("agent", keep_commands(2));
  PilotSpec spec{scenario};
  spec.hold_before = 4;  // commands for segments 0-3 written, 2 and 3 kept

  auto first = start_service(config);
  ASSERT_TRUE(agent.wait_matched());
  agent.fly(registration_for(scenario, 5, 11), spec);
  ASSERT_TRUE(agent.wait_held(5, kWait));
  first->deactivate();
  first->shutdown();
  first.reset();
  EXPECT_TRUE(agent.wait_status_disposed(5, kWait));

  auto second = start_service(config);
  const auto refused = agent.wait_status(5, [&](const StatusEvent& e) {
    return e.valid && !e.status.accepted() &&
           dds::same_participant(e.writer, second->participant_guid());
  });
  ASSERT_TRUE(refused.has_value());
  EXPECT_EQ(refused->status.reason_code(), msg::REASON_RESUME_CONFLICT);
  const std::string reason = refused->status.reason().to_string();
  // Segment 2, or 3 if the agent's command for segment 4 (after the new acceptance) pushed
  // segment 2 out of its writer before the new service received it.
  EXPECT_TRUE(reason.find("first command is for segment 2") != std::string::npos ||
              reason.find("first command is for segment 3") != std::string::npos)
      << reason;
  EXPECT_NE(reason.find("never came"), std::string::npos) << reason;
  EXPECT_NE(reason.find("segments flown: 0 of 6"), std::string::npos) << reason;
  EXPECT_EQ(second->stats().rejected(msg::REASON_RESUME_CONFLICT), 1u);
  EXPECT_EQ(second->uav_state(5), UavState::failed);
}

}  // namespace
}  // namespace skylink::netsvc::testing
