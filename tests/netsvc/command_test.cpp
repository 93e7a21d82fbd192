// Commands over DDS: unknown UAV, finished UAV, wrong segment, speed outside the feasible set,
// another participant's writer, and a flood; each is dropped and counted, never clamped, and
// the good UAVs fly on.
#include <gtest/gtest.h>

#include <limits>
#include <optional>
#include <thread>
#include <vector>

#include "mission_reference.hpp"
#include "service_fixture.hpp"
#include "skylink/dds/kpi_translation.hpp"
#include "skylink/dds/status_translation.hpp"
#include "support/test_participant.hpp"
#include "support/test_reader.hpp"
#include "support/test_writer.hpp"
#include "test_agent.hpp"

namespace skylink::netsvc::testing {
namespace {

TEST(NetsvcCommand, BadCommandsAreDroppedAndCounted) {
  const Scenario scenario = small_scenario();
  auto service = start_service(test_config(scenario));
  TestAgent agent("agent", keep_all_commands());  // several commands per UAV at once
  ASSERT_TRUE(agent.wait_matched());
  // a_max = 0.5 m/s^2 over 50 m segments: from v_min = 1 m/s at most sqrt(1 + 2 * 0.5 * 50)
  // = 7.14 m/s is reachable, so 8 m/s, a speed of the set, is not feasible for segment 0.
  msg::Registration r = registration_for(scenario, 1, 5);
  r.a_max_mps2(0.5);
  agent.register_uav(r);
  agent.fly(registration_for(scenario, 2, 6), PilotSpec{scenario});  // the good UAV
  ASSERT_TRUE(agent.wait_accepted(1));

  agent.send_command(999, 0, 5.0);                                     // unknown
  agent.send_command(1, 0, 8.0);                                       // infeasible
  agent.send_command(1, 0, 5.5);                                       // not in the set
  agent.send_command(1, 0, std::numeric_limits<double>::quiet_NaN());  // not a speed
  agent.send_command(1, 0, 7.0 + 1e-6);  // 1e-6 off a speed: more than 1e-9, not clamped
  ASSERT_TRUE(service->wait_for(
      [](const ServiceStats& s) {
        return s.dropped(DropReason::unknown) == 1 && s.dropped(DropReason::bad_speed) == 4;
      },
      kWait))
      << service->summary_line();
  EXPECT_EQ(service->uav_state(1), UavState::registered);  // nothing changed

  // Within 1e-9 of a speed it is that speed.
  agent.send_command(1, 0, 7.0 + 1e-10);
  const auto first = agent.wait_kpis(1, 1, kWait);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].segment_index(), 0u);
  agent.send_command(1, 0, 7.0);  // segment 0 again, after its KPI
  agent.send_command(1, 3, 5.0);  // a segment after the next one
  ASSERT_TRUE(service->wait_for(
      [](const ServiceStats& s) { return s.dropped(DropReason::wrong_segment) == 2; }, kWait));
  const auto rest = fly_by_hand(agent, r, 1);
  ASSERT_EQ(rest.size(), 5u);
  ASSERT_TRUE(rest.back().done());
  agent.send_command(1, 6, 1.0);  // the UAV is done
  agent.send_command(1, 5, 1.0);
  ASSERT_TRUE(service->wait_for(
      [](const ServiceStats& s) { return s.dropped(DropReason::done) == 2; }, kWait));

  ASSERT_TRUE(agent.wait_done(2, kWait));
  const ReferenceRun reference = reference_run(scenario, 2, 6, parse_policy_spec("ucb"));
  const auto flights = agent.flights(2);
  ASSERT_EQ(flights.size(), 1u);
  ASSERT_EQ(flights[0].kpis.size(), reference.kpis.size());
  for (std::size_t k = 0; k < reference.kpis.size(); ++k) {
    expect_same_kpi(flights[0].kpis[k], reference.kpis[k]);
  }
  const std::string summary = service->summary_line();
  EXPECT_NE(summary.find("dropped unknown=1 done=2 wrong_segment=2 bad_speed=4 wrong_writer=0"),
            std::string::npos)
      << summary;
}

TEST(NetsvcCommand, FloodFromAHostileWriterWhileFiveUavsComplete) {
  const Scenario scenario = small_scenario();
  // The done UAVs stay known for the whole flood (test_config's long linger), however slow the
  // machine: commands for them are wrong_writer, never unknown.
  auto service = start_service(test_config(scenario));
  TestAgent agent("agent");
  // KEEP_ALL, so that every one of the hostile writer's samples is delivered (and counted).
  TestAgent hostile("hostile", keep_all_commands());
  ASSERT_TRUE(agent.wait_matched());
  ASSERT_TRUE(hostile.wait_matched());

  const std::vector<std::uint32_t> good{11, 12, 13, 14, 15};
  for (const std::uint32_t id : good) {
    PilotSpec spec{scenario};
    spec.hold_before = 0;  // registered, waiting to be released
    agent.fly(registration_for(scenario, id, id), spec);
  }
  for (const std::uint32_t id : good) ASSERT_TRUE(agent.wait_held(id, kWait));

  // 10,000 bad commands: half for the good UAVs (another participant's: wrong_writer), half
  // for 50 unknown uav_ids.
  constexpr std::uint32_t kFlood = 10'000;
  std::thread flood([&] {
    for (std::uint32_t i = 0; i < kFlood; ++i) {
      const std::uint32_t id = i % 2 == 0 ? good[(i / 2) % good.size()] : 5'000 + i % 50;
      hostile.send_command(id, i % 6, 1.0 + i % 20);
    }
  });
  for (const std::uint32_t id : good) agent.release(id);
  for (const std::uint32_t id : good) EXPECT_TRUE(agent.wait_done(id, kWait)) << "uav " << id;
  flood.join();

  ASSERT_TRUE(service->wait_for(
      [&](const ServiceStats& s) {
        return s.dropped(DropReason::wrong_writer) + s.dropped(DropReason::unknown) == kFlood;
      },
      kWait))
      << service->summary_line();
  const ServiceStats stats = service->stats();
  EXPECT_EQ(stats.dropped(DropReason::wrong_writer), kFlood / 2);
  EXPECT_EQ(stats.dropped(DropReason::unknown), kFlood / 2);
  EXPECT_EQ(stats.commands_accepted, good.size() * 6);
  EXPECT_EQ(stats.in(UavState::done), good.size());
  const std::string summary = service->summary_line();
  EXPECT_NE(summary.find("unknown=5000"), std::string::npos) << summary;
  EXPECT_NE(summary.find("wrong_writer=5000"), std::string::npos) << summary;

  // The flood changed nothing: every good UAV flew exactly the offline mission.
  for (const std::uint32_t id : good) {
    const ReferenceRun reference = reference_run(scenario, id, id, parse_policy_spec("ucb"));
    const auto flights = agent.flights(id);
    ASSERT_EQ(flights.size(), 1u);
    ASSERT_EQ(flights[0].kpis.size(), reference.kpis.size());
    for (std::size_t k = 0; k < reference.kpis.size(); ++k) {
      expect_same_kpi(flights[0].kpis[k], reference.kpis[k]);
    }
  }
}

// A KPI is VOLATILE: written before the service's writer matched the agent's reader, it would
// never arrive. The service holds it until a link_kpi reader of the agent's participant is
// matched (here: created late on purpose).
TEST(NetsvcCommand, KpiWaitsForTheAgentsReader) {
  const Scenario scenario = small_scenario();
  auto service = start_service(test_config(scenario));
  auto participant = dds::testing::make_test_participant("late_reader");
  dds::testing::TestWriter<msg::Registration> registrations(*participant);
  dds::testing::TestWriter<msg::SpeedCommand> commands(*participant);
  dds::testing::TestReader<msg::RegistrationStatus> statuses(*participant);
  registrations.init();
  commands.init();
  statuses.init();
  ASSERT_TRUE(commands.wait_discovery(1));
  const msg::Registration r = registration_for(scenario, 6, 6);
  ASSERT_EQ(registrations.send(r), eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
  // The service's hello to our registration writer (status.idl) may come before the answer.
  std::optional<msg::RegistrationStatus> answer;
  for (int i = 0; i < 2 && !answer; ++i) {
    for (const auto& s : statuses.block_for(1)) {
      if (!dds::is_writer_heard(s.data)) answer = s.data;
    }
  }
  ASSERT_TRUE(answer.has_value()) << "no answer to the registration";
  ASSERT_EQ(answer->uav_id(), 6u);
  ASSERT_TRUE(answer->accepted());
  commands.send(dds::make_speed_command(6, 0, r.v_min_mps()));
  ASSERT_TRUE(service->wait_for([](const ServiceStats& s) { return s.kpis_held == 1; }, kWait));
  EXPECT_EQ(service->stats().kpis_published, 0u);
  EXPECT_EQ(service->uav_state(6), UavState::registered);  // still in flight: no expiry

  dds::testing::TestReader<msg::LinkKpi> kpis(*participant);
  kpis.init();
  const auto received = kpis.block_for(1);
  ASSERT_EQ(received.size(), 1u);
  EXPECT_EQ(received[0].data.segment_index(), 0u);
  // The count follows the write's return, and the reader may hold the sample before that.
  EXPECT_TRUE(service->wait_for(
      [](const ServiceStats& s) { return s.kpis_held == 0 && s.kpis_published == 1; }, kWait));
  EXPECT_EQ(service->uav_state(6), UavState::flying);
}

}  // namespace
}  // namespace skylink::netsvc::testing
