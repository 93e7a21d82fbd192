// What the netsvc tests share: a small scenario (a 300 m path in 6 segments over a few cells,
// exact link model) so that a mission flies in milliseconds, registrations built from it, and
// a service on this process's test domain and partition.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>

#include "skylink/config/scenario.hpp"
#include "skylink/kpiPubSubTypes.h"
#include "skylink/netsvc/network_service.hpp"
#include "skylink/registrationPubSubTypes.h"
#include "test_agent.hpp"

namespace skylink::netsvc::testing {

// Bounded waits for things that must happen (generous: they only matter when broken).
inline constexpr std::chrono::seconds kWait{30};

Scenario small_scenario();

// The Registration of the scenario's UAV and mission (RD path) with this seed.
msg::Registration registration_for(const Scenario& scenario, std::uint32_t uav_id,
                                   std::uint64_t seed);

// Service settings for tests: the test domain, partition and QoS file, 2 workers, no periodic
// summary, the default command deadline (10 s), a long linger (600 s).
NetsvcConfig test_config(const Scenario& scenario = small_scenario());

// Flies the UAV from the test thread, always at the slowest feasible speed (v_min for segment
// 0, then each KPI's next_v_lo), from `from_segment` to the end. Returns the KPIs of that
// flight; fewer if one did not come.
std::vector<msg::LinkKpi> fly_by_hand(TestAgent& agent, const msg::Registration& registration,
                                      std::uint32_t from_segment = 0);

// A command writer QoS edit: KEEP_ALL with room for 128,000 samples over 64 uav_ids, so that
// every command a test writes is delivered (the profile's KEEP_LAST 4 drops the oldest of a
// UAV's commands not yet sent).
dds::WriterQosEdit keep_all_commands();
// The command writer of an agent that keeps its commands (skylink-agent --keep-commands), for
// a service with service.resume.
dds::WriterQosEdit keep_commands(std::int32_t depth = 200);

// A configured and activated service.
std::unique_ptr<NetworkService> start_service(const NetsvcConfig& config);

}  // namespace skylink::netsvc::testing
