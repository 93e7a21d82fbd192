// Lock-step equivalence: an agent running core's policy exactly as protocol step 5 over DDS
// gets, segment by segment, the KPIs of core's run_mission with the same scenario, seed and
// policy (what `skylink fly` computes), equal to the last bit. Also with the realtime clock.
#include <gtest/gtest.h>

#include <vector>

#include "eventful_a3.hpp"
#include "mission_reference.hpp"
#include "service_fixture.hpp"
#include "test_agent.hpp"

namespace skylink::netsvc::testing {
namespace {

void expect_flight_equals_reference(TestAgent& agent, const Scenario& scenario,
                                    std::uint32_t uav_id, std::uint64_t seed,
                                    const PolicySpec& policy) {
  const ReferenceRun reference = reference_run(scenario, uav_id, seed, policy);
  const auto flights = agent.flights(uav_id);
  ASSERT_EQ(flights.size(), 1u);
  const Flight& flight = flights[0];
  ASSERT_TRUE(flight.done);
  EXPECT_EQ(flight.speeds_mps, reference.speeds_mps);
  ASSERT_EQ(flight.kpis.size(), reference.kpis.size());
  for (std::size_t k = 0; k < reference.kpis.size(); ++k) {
    expect_same_kpi(flight.kpis[k], reference.kpis[k]);
  }
}

TEST(NetsvcEquivalence, LockstepKpisEqualTheOfflineRun) {
  const Scenario scenario = small_scenario();
  auto service = start_service(test_config(scenario));
  TestAgent agent("agent");
  ASSERT_TRUE(agent.wait_matched());
  const PolicySpec ucb = parse_policy_spec("ucb");
  const PolicySpec random = parse_policy_spec("random");
  // Several UAVs at once, each against its own reference.
  agent.fly(registration_for(scenario, 1, 21), PilotSpec{scenario, ucb});
  agent.fly(registration_for(scenario, 2, 22), PilotSpec{scenario, ucb});
  agent.fly(registration_for(scenario, 3, 23), PilotSpec{scenario, random});
  for (std::uint32_t id : {1u, 2u, 3u}) ASSERT_TRUE(agent.wait_done(id, kWait)) << id;
  expect_flight_equals_reference(agent, scenario, 1, 21, ucb);
  expect_flight_equals_reference(agent, scenario, 2, 22, ucb);
  expect_flight_equals_reference(agent, scenario, 3, 23, random);
  const ServiceStats stats = service->stats();
  EXPECT_EQ(stats.kpis_published, 18u);
  EXPECT_EQ(stats.dropped_total(), 0u);
}

TEST(NetsvcEquivalence, HundredUavsAtOnce) {
  // Past Fast DDS's default of 10 instances per endpoint, with every UAV still exact.
  const Scenario scenario = small_scenario();
  NetsvcConfig config = test_config(scenario);
  config.service.max_uavs = 100;
  auto service = start_service(config);
  TestAgent agent("agent");
  ASSERT_TRUE(agent.wait_matched());
  const PolicySpec ucb = parse_policy_spec("ucb");
  constexpr std::uint32_t kUavs = 100;
  for (std::uint32_t id = 1; id <= kUavs; ++id) {
    agent.fly(registration_for(scenario, id, 1000 + id), PilotSpec{scenario, ucb});
  }
  for (std::uint32_t id = 1; id <= kUavs; ++id) ASSERT_TRUE(agent.wait_done(id, kWait)) << id;
  for (std::uint32_t id = 1; id <= kUavs; ++id) {
    expect_flight_equals_reference(agent, scenario, id, 1000 + id, ucb);
  }
  const ServiceStats stats = service->stats();
  EXPECT_EQ(stats.kpis_published, kUavs * 6);
  EXPECT_EQ(stats.in(UavState::done), kUavs);
  EXPECT_EQ(stats.dropped_total(), 0u);
}

TEST(NetsvcEquivalence, LongerMissionOnThePaperSpeedSet) {
  Scenario scenario = small_scenario();
  scenario.uav = UavConfig{};  // V = {1, ..., 30} m/s, a_max = 5 m/s^2 (paper Table I)
  scenario.mission.path_length_m = 1200.0;
  scenario.mission.segments = 40;
  scenario.mission.sample_spacing_m = 5.0;
  auto service = start_service(test_config(scenario));
  TestAgent agent("agent");
  ASSERT_TRUE(agent.wait_matched());
  const PolicySpec ucb = parse_policy_spec("ucb");
  agent.fly(registration_for(scenario, 40, 77), PilotSpec{scenario, ucb});
  ASSERT_TRUE(agent.wait_done(40, kWait));
  expect_flight_equals_reference(agent, scenario, 40, 77, ucb);
}

TEST(NetsvcEquivalence, A3HandoverModelKpisEqualTheOfflineRun) {
  // The a3 model's events travel in the KPI: tuned (no A3 offset, a long T_pp, an early radio
  // link failure) so that these short missions have handover failures, radio link failures,
  // ping-pongs and interruptions.
  const Scenario scenario = test::with_eventful_a3(small_scenario());
  auto service = start_service(test_config(scenario));
  TestAgent agent("agent");
  ASSERT_TRUE(agent.wait_matched());
  const PolicySpec ucb = parse_policy_spec("ucb");
  for (std::uint32_t id : {1u, 2u, 3u}) {
    agent.fly(registration_for(scenario, id, 40 + id), PilotSpec{scenario, ucb});
  }
  for (std::uint32_t id : {1u, 2u, 3u}) ASSERT_TRUE(agent.wait_done(id, kWait)) << id;
  std::uint64_t failures = 0, rlfs = 0, ping_pongs = 0;
  double interruption_s = 0.0;
  for (std::uint32_t id : {1u, 2u, 3u}) {
    expect_flight_equals_reference(agent, scenario, id, 40 + id, ucb);
    for (const msg::LinkKpi& k : agent.flights(id).at(0).kpis) {
      failures += k.ho_failures_segment();
      rlfs += k.rlf_count_segment();
      ping_pongs += k.ping_pongs_segment();
      interruption_s += k.interruption_s();
    }
  }
  // Without events the equality above would hold for fields that never travel.
  EXPECT_GT(failures, 0u);
  EXPECT_GT(rlfs, 0u);
  EXPECT_GT(ping_pongs, 0u);
  EXPECT_GT(interruption_s, 0.0);
}

TEST(NetsvcEquivalence, RealtimeClockGivesTheSameKpis) {
  const Scenario scenario = small_scenario();
  NetsvcConfig config = test_config(scenario);
  config.service.clock = ClockMode::realtime;
  config.service.time_scale = 1e-3;  // a 20 s segment takes 20 ms
  auto service = start_service(config);
  TestAgent agent("agent");
  ASSERT_TRUE(agent.wait_matched());
  const PolicySpec ucb = parse_policy_spec("ucb");
  agent.fly(registration_for(scenario, 1, 31), PilotSpec{scenario, ucb});
  agent.fly(registration_for(scenario, 2, 32), PilotSpec{scenario, ucb});
  ASSERT_TRUE(agent.wait_done(1, kWait));
  ASSERT_TRUE(agent.wait_done(2, kWait));
  expect_flight_equals_reference(agent, scenario, 1, 31, ucb);
  expect_flight_equals_reference(agent, scenario, 2, 32, ucb);
}

}  // namespace
}  // namespace skylink::netsvc::testing
