// Registrations over DDS: bad fields, re-registrations, another participant's UAV, capacity
// and shutdown. In every case the good UAV next to it still flies to completion.
#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "mission_reference.hpp"
#include "service_fixture.hpp"
#include "skylink/dds/status_translation.hpp"
#include "test_agent.hpp"

namespace skylink::netsvc::testing {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

struct BadCase {
  std::uint32_t uav_id;
  std::string field;  // the field the reason must name
  std::function<void(msg::Registration&)> spoil;
};

// The hello (status.idl): once the service's registration reader matched a writer, it says so
// on that writer's own status instance, before any registration, and withdraws it when the
// writer's first registration arrives.
TEST(NetsvcRegistration, TheServiceSaysHelloToARegistrationWriterUntilItsFirstRegistration) {
  const Scenario scenario = small_scenario();
  auto service = start_service(test_config(scenario));
  TestAgent agent("agent");
  ASSERT_TRUE(agent.wait_matched());
  const dds::WriterGuid writer = agent.registration_writer_guid();
  const auto hello = agent.wait_status(msg::WRITER_HEARD_UAV_ID, [](const StatusEvent& e) {
    return e.valid && e.status.reason_code() == msg::REASON_WRITER_HEARD;
  });
  ASSERT_TRUE(hello.has_value()) << "no hello before any registration";
  EXPECT_EQ(dds::registration_writer_of(hello->status), writer);
  EXPECT_FALSE(hello->status.accepted());
  EXPECT_TRUE(agent.statuses(1).empty());

  agent.fly(registration_for(scenario, 1, 11), PilotSpec{scenario});
  EXPECT_TRUE(agent.wait_status(msg::WRITER_HEARD_UAV_ID, [](const StatusEvent& e) {
    return !e.valid &&
           e.instance_state == eprosima::fastdds::dds::NOT_ALIVE_DISPOSED_INSTANCE_STATE;
  }));
  EXPECT_TRUE(agent.wait_done(1));
  // One hello per match: the registration did not bring another.
  std::size_t hellos = 0;
  for (const StatusEvent& e : agent.statuses(msg::WRITER_HEARD_UAV_ID)) hellos += e.valid ? 1 : 0;
  EXPECT_EQ(hellos, 1U);
}

TEST(NetsvcRegistration, BadFieldsAreRejectedNamingTheFieldWhileAGoodUavFlies) {
  const Scenario scenario = small_scenario();
  auto service = start_service(test_config(scenario));
  TestAgent agent("agent");
  ASSERT_TRUE(agent.wait_matched());

  const std::vector<BadCase> cases{
      {101, "registration.altitude_m", [](msg::Registration& r) { r.altitude_m(kNaN); }},
      {102, "registration.v_max_mps", [](msg::Registration& r) { r.v_max_mps(kInf); }},
      {103, "registration.altitude_m", [](msg::Registration& r) { r.altitude_m(20.0); }},
      {104, "registration.altitude_m", [](msg::Registration& r) { r.altitude_m(301.0); }},
      {105, "registration.v_max_mps",
       [](msg::Registration& r) {
         r.v_min_mps(15.0);
         r.v_max_mps(10.0);
       }},
      {106, "registration.v_step_mps", [](msg::Registration& r) { r.v_step_mps(0.0); }},
      {107, "registration.v_step_mps", [](msg::Registration& r) { r.v_step_mps(-1.0); }},
      {108, "registration.path_length_m", [](msg::Registration& r) { r.path_length_m(0.0); }},
      {109, "registration.waypoints",
       [](msg::Registration& r) {
         // One more than the IDL bound, which Fast DDS does not enforce (docs/dds.md).
         r.waypoints().resize(msg::MAX_WAYPOINTS + 1);
         for (std::size_t i = 0; i < r.waypoints().size(); ++i) {
           r.waypoints()[i].x_m(static_cast<double>(i));
         }
       }},
  };
  agent.fly(registration_for(scenario, 1, 11), PilotSpec{scenario});
  for (const BadCase& c : cases) {
    msg::Registration r = registration_for(scenario, c.uav_id, 7);
    c.spoil(r);
    agent.register_uav(r);
  }
  for (const BadCase& c : cases) {
    const auto status = agent.wait_rejected(c.uav_id, msg::REASON_INVALID_FIELD);
    ASSERT_TRUE(status.has_value()) << "uav " << c.uav_id;
    EXPECT_FALSE(status->status.accepted());
    EXPECT_NE(status->status.reason().to_string().find(c.field), std::string::npos)
        << "uav " << c.uav_id << ": " << status->status.reason().to_string();
    EXPECT_EQ(service->uav_state(c.uav_id), std::nullopt);  // nothing is kept of them
  }
  ASSERT_TRUE(agent.wait_done(1, kWait));
  const auto flights = agent.flights(1);
  ASSERT_EQ(flights.size(), 1u);
  EXPECT_EQ(flights[0].kpis.size(), 6u);
  const ServiceStats stats = service->stats();
  EXPECT_EQ(stats.rejected(msg::REASON_INVALID_FIELD), cases.size());
  EXPECT_EQ(stats.registrations_accepted, 1u);
  EXPECT_EQ(stats.in(UavState::done), 1u);
}

TEST(NetsvcRegistration, IdenticalIsAnsweredAgainDifferentIsConflictingUntilDone) {
  const Scenario scenario = small_scenario();
  auto service = start_service(test_config(scenario));
  TestAgent agent("agent");
  ASSERT_TRUE(agent.wait_matched());
  const msg::Registration r = registration_for(scenario, 5, 3);
  agent.register_uav(r);
  ASSERT_TRUE(agent.wait_accepted(5));

  agent.register_uav(r);  // identical: answered again, nothing else changes
  ASSERT_TRUE(service->wait_for(
      [](const ServiceStats& s) { return s.registrations_answered_again == 1; }, kWait));
  msg::Registration other = r;
  other.altitude_m(r.altitude_m() + 10.0);
  agent.register_uav(other);
  const auto conflict = agent.wait_rejected(5, msg::REASON_CONFLICTING_REREGISTRATION);
  ASSERT_TRUE(conflict.has_value());
  EXPECT_NE(conflict->status.reason().to_string().find("another mission"), std::string::npos)
      << conflict->status.reason().to_string();
  const auto accepted_count = [&] {
    std::size_t n = 0;
    for (const StatusEvent& e : agent.statuses(5)) n += e.valid && e.status.accepted() ? 1 : 0;
    return n;
  };
  EXPECT_EQ(accepted_count(), 2u);

  // The first mission still flies, at its own altitude.
  const auto flown = fly_by_hand(agent, r);
  ASSERT_EQ(flown.size(), 6u);
  EXPECT_EQ(flown.front().z_m(), r.altitude_m());
  EXPECT_TRUE(flown.back().done());
  EXPECT_EQ(service->uav_state(5), UavState::done);

  // Done: the identical registration is answered again; a different one is a new mission.
  agent.register_uav(r);
  ASSERT_TRUE(service->wait_for(
      [](const ServiceStats& s) { return s.registrations_answered_again == 2; }, kWait));
  EXPECT_EQ(service->uav_state(5), UavState::done);
  agent.register_uav(other);
  ASSERT_TRUE(service->wait_for([](const ServiceStats& s) { return s.registrations_accepted == 2; },
                                kWait));
  EXPECT_EQ(service->uav_state(5), UavState::registered);
  const auto again = fly_by_hand(agent, other);
  ASSERT_EQ(again.size(), 6u);
  EXPECT_EQ(again.front().z_m(), other.altitude_m());
}

TEST(NetsvcRegistration, AnotherParticipantCannotTakeALiveUav) {
  const Scenario scenario = small_scenario();
  auto service = start_service(test_config(scenario));
  TestAgent owner("owner");
  TestAgent intruder("intruder");
  ASSERT_TRUE(owner.wait_matched());
  ASSERT_TRUE(intruder.wait_matched());
  const msg::Registration r = registration_for(scenario, 9, 4);
  owner.register_uav(r);
  ASSERT_TRUE(owner.wait_accepted(9));

  intruder.register_uav(r);  // even the identical mission: the UAV is the owner's
  const auto refused = intruder.wait_rejected(9, msg::REASON_WRONG_WRITER);
  ASSERT_TRUE(refused.has_value());
  EXPECT_TRUE(dds::same_participant(refused->writer, service->participant_guid()));
  // Its commands are dropped, never flown.
  for (std::uint32_t k = 0; k < 3; ++k) intruder.send_command(9, 0, r.v_min_mps());
  ASSERT_TRUE(service->wait_for(
      [](const ServiceStats& s) { return s.dropped(DropReason::wrong_writer) == 3; }, kWait));

  const auto flown = fly_by_hand(owner, r);
  ASSERT_EQ(flown.size(), 6u);
  EXPECT_TRUE(flown.back().done());
  const ServiceStats stats = service->stats();
  EXPECT_EQ(stats.rejected(msg::REASON_WRONG_WRITER), 1u);
  EXPECT_EQ(stats.commands_accepted, 6u);
}

TEST(NetsvcRegistration, CapacityIsMaxUavsLiveUavs) {
  const Scenario scenario = small_scenario();
  NetsvcConfig config = test_config(scenario);
  config.service.max_uavs = 2;
  auto service = start_service(config);
  TestAgent agent("agent");
  ASSERT_TRUE(agent.wait_matched());
  const msg::Registration a = registration_for(scenario, 1, 1);
  const msg::Registration b = registration_for(scenario, 2, 2);
  const msg::Registration c = registration_for(scenario, 3, 3);
  agent.register_uav(a);
  agent.register_uav(b);
  ASSERT_TRUE(agent.wait_accepted(1));
  ASSERT_TRUE(agent.wait_accepted(2));
  agent.register_uav(c);
  const auto full = agent.wait_rejected(3, msg::REASON_CAPACITY);
  ASSERT_TRUE(full.has_value());
  EXPECT_NE(full->status.reason().to_string().find("max_uavs"), std::string::npos);

  // A finished UAV frees its place.
  ASSERT_EQ(fly_by_hand(agent, a).size(), 6u);
  agent.register_uav(c);
  ASSERT_TRUE(agent.wait_accepted(3));
  ASSERT_EQ(fly_by_hand(agent, c).size(), 6u);
  ASSERT_EQ(fly_by_hand(agent, b).size(), 6u);
}

TEST(NetsvcRegistration, StoppingServiceAnswersShuttingDown) {
  const Scenario scenario = small_scenario();
  auto service = start_service(test_config(scenario));
  TestAgent agent("agent");
  ASSERT_TRUE(agent.wait_matched());
  const msg::Registration flying = registration_for(scenario, 1, 1);
  agent.register_uav(flying);
  ASSERT_TRUE(agent.wait_accepted(1));
  ASSERT_EQ(agent.wait_kpis(1, 0).size(), 0u);
  agent.send_command(1, 0, flying.v_min_mps());
  ASSERT_EQ(agent.wait_kpis(1, 1, kWait).size(), 1u);

  service->stop_accepting();
  agent.register_uav(registration_for(scenario, 2, 2));
  ASSERT_TRUE(agent.wait_rejected(2, msg::REASON_SHUTTING_DOWN).has_value());
  agent.send_command(1, 1, agent.kpis(1).back().next_v_lo_mps());
  ASSERT_TRUE(service->wait_for(
      [](const ServiceStats& s) { return s.dropped(DropReason::shutting_down) == 1; }, kWait));

  service->deactivate();  // disposes every instance
  EXPECT_TRUE(agent.wait_status_disposed(1, kWait));
  EXPECT_TRUE(agent.wait_status_disposed(2, kWait));
  EXPECT_EQ(service->uav_state(1), std::nullopt);
}

}  // namespace
}  // namespace skylink::netsvc::testing
