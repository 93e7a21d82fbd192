// Silent agents: a UAV whose agent sends no valid command within command_deadline_s expires
// (REASON_EXPIRED), its instances are disposed, and the other UAVs are unaffected. Finished
// UAVs are disposed after done_linger_s.
#include <gtest/gtest.h>

#include <string>

#include "service_fixture.hpp"
#include "test_agent.hpp"

namespace skylink::netsvc::testing {
namespace {

NetsvcConfig short_deadlines() {
  NetsvcConfig config = test_config();
  // Short, yet far above a lock-step round trip (well under a millisecond here).
  config.service.command_deadline_s = 1.0;
  config.service.done_linger_s = 0.2;
  return config;
}

TEST(NetsvcExpiry, SilentAgentExpiresWhileAnotherUavCompletes) {
  const NetsvcConfig config = short_deadlines();
  auto service = start_service(config);
  TestAgent silent("silent");
  TestAgent agent("agent");
  ASSERT_TRUE(silent.wait_matched());
  ASSERT_TRUE(agent.wait_matched());

  silent.register_uav(registration_for(config.scenario, 7, 1));  // and never commands
  const msg::Registration quitter = registration_for(config.scenario, 8, 2);
  silent.register_uav(quitter);
  ASSERT_TRUE(silent.wait_accepted(8));
  silent.send_command(8, 0, quitter.v_min_mps());  // one segment, then silence
  agent.fly(registration_for(config.scenario, 9, 3), PilotSpec{config.scenario});

  const auto expired = silent.wait_rejected(7, msg::REASON_EXPIRED);
  ASSERT_TRUE(expired.has_value());
  EXPECT_NE(expired->status.reason().to_string().find("segment 0"), std::string::npos)
      << expired->status.reason().to_string();
  const auto quit = silent.wait_rejected(8, msg::REASON_EXPIRED);
  ASSERT_TRUE(quit.has_value());
  EXPECT_NE(quit->status.reason().to_string().find("segment 1"), std::string::npos)
      << quit->status.reason().to_string();
  EXPECT_EQ(silent.kpis(8).size(), 1u);
  // Then the status instances go (after the linger time).
  EXPECT_TRUE(silent.wait_status_disposed(7, kWait));
  EXPECT_TRUE(silent.wait_status_disposed(8, kWait));

  ASSERT_TRUE(agent.wait_done(9, kWait));
  EXPECT_EQ(agent.flights(9).at(0).kpis.size(), 6u);
  ASSERT_TRUE(service->wait_for(
      [](const ServiceStats& s) {
        return s.missions_expired == 2 && s.missions_done == 1 && s.in(UavState::expired) == 0;
      },
      kWait));
  EXPECT_EQ(service->uav_state(7), std::nullopt);
  EXPECT_EQ(service->uav_state(8), std::nullopt);

  // A late command for the expired UAV finds nothing; a new registration starts afresh.
  silent.send_command(7, 0, 1.0);
  ASSERT_TRUE(service->wait_for(
      [](const ServiceStats& s) { return s.dropped(DropReason::unknown) == 1; }, kWait));
}

TEST(NetsvcExpiry, DoneUavIsDisposedAfterTheLinger) {
  const NetsvcConfig config = short_deadlines();
  auto service = start_service(config);
  TestAgent agent("agent");
  ASSERT_TRUE(agent.wait_matched());
  agent.fly(registration_for(config.scenario, 4, 4), PilotSpec{config.scenario});
  ASSERT_TRUE(agent.wait_done(4, kWait));
  EXPECT_TRUE(agent.wait_status_disposed(4, kWait));
  ASSERT_TRUE(
      service->wait_for([](const ServiceStats& s) { return s.in(UavState::done) == 0; }, kWait));
  EXPECT_EQ(service->stats().missions_done, 1u);
  EXPECT_EQ(service->stats().missions_expired, 0u);  // done UAVs never expire
}

}  // namespace
}  // namespace skylink::netsvc::testing
