// The service's limits on one registration over DDS: the service section's bounds and served
// altitudes reach the registration check, a registration over one is refused naming its
// field, value and range, and a good UAV next to them flies to completion.
#include <gtest/gtest.h>

#include <string>

#include "service_fixture.hpp"
#include "test_agent.hpp"

namespace skylink::netsvc::testing {
namespace {

// The reason of uav_id's REASON_INVALID_FIELD answer ("" when none came).
std::string invalid_field_reason(TestAgent& agent, std::uint32_t uav_id) {
  const auto status = agent.wait_rejected(uav_id, msg::REASON_INVALID_FIELD);
  return status ? status->status.reason().to_string() : std::string();
}

TEST(NetsvcRegistrationLimits, OverABoundOrAtAnAltitudeWithoutARadioMapIsRefused) {
  Scenario scenario = small_scenario();  // 300 m in 6 segments, samples every 2 m, at 150 m
  scenario.radio_map.enabled = true;
  scenario.radio_map.step_m = 50.0;  // a coarse map of the 2 km area: built at once
  scenario.radio_map.cache_dir = "none";
  NetsvcConfig config = test_config(scenario);
  config.service.altitudes_m = {150.0, 120.0};
  config.service.max_segment_samples = 25;  // the scenario's 50 m / 2 m exactly
  config.service.max_path_vertices = 16;    // the scenario's bound: 4 + 300 * 0.031 = 13.3
  auto service = start_service(config);
  TestAgent agent("agent");
  ASSERT_TRUE(agent.wait_matched());

  agent.fly(registration_for(scenario, 1, 11), PilotSpec{scenario});
  msg::Registration other_altitude = registration_for(scenario, 2, 12);
  other_altitude.altitude_m(120.0);
  agent.register_uav(other_altitude);
  msg::Registration unserved = registration_for(scenario, 3, 13);
  unserved.altitude_m(150.001);
  agent.register_uav(unserved);
  msg::Registration dense = registration_for(scenario, 4, 14);
  dense.sample_spacing_m(1.9);  // 26.3 samples a segment
  agent.register_uav(dense);
  msg::Registration long_path = registration_for(scenario, 5, 15);
  long_path.path_length_m(600.0);   // 4 + 600 * 0.031 = 22.6 vertices
  long_path.sample_spacing_m(4.0);  // 25 samples a segment
  agent.register_uav(long_path);

  ASSERT_TRUE(agent.wait_accepted(2).has_value());
  const std::string altitude = invalid_field_reason(agent, 3);
  EXPECT_NE(altitude.find("registration.altitude_m: got 150.001, allowed one of [150, 120] "
                          "(service.altitudes_m"),
            std::string::npos)
      << altitude;
  const std::string samples = invalid_field_reason(agent, 4);
  EXPECT_NE(samples.find("registration.sample_spacing_m: got 1.9, allowed [2, 50] (at most 25 "
                         "link samples per segment, service.max_segment_samples)"),
            std::string::npos)
      << samples;
  const std::string vertices = invalid_field_reason(agent, 5);
  EXPECT_NE(vertices.find("registration.path_length_m: got 600, allowed (0, "), std::string::npos)
      << vertices;
  EXPECT_NE(vertices.find("service.max_path_vertices"), std::string::npos) << vertices;

  ASSERT_TRUE(agent.wait_done(1, kWait));
  EXPECT_EQ(agent.flights(1).at(0).kpis.size(), 6u);
  const ServiceStats stats = service->stats();
  EXPECT_EQ(stats.rejected(msg::REASON_INVALID_FIELD), 3u);
  EXPECT_EQ(stats.registrations_accepted, 2u);
}

}  // namespace
}  // namespace skylink::netsvc::testing
