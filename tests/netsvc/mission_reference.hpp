// The offline reference for the equivalence checks: the same mission flown in-process with
// core's run_mission (what `skylink fly` does), turned into the LinkKpis the service must send.
#pragma once

#include <cstdint>
#include <vector>

#include "skylink/config/scenario.hpp"
#include "skylink/kpiPubSubTypes.h"
#include "skylink/mission/policy_spec.hpp"

namespace skylink::netsvc::testing {

struct ReferenceRun {
  std::vector<msg::LinkKpi> kpis;  // per segment
  std::vector<double> speeds_mps;  // the policy's choice per segment
};

// run_mission on MissionWorld(scenario) with mission seed `seed`, the policy
// make_policy(spec, speeds, learning, seed) and world.make_sampler(altitude).
ReferenceRun reference_run(const Scenario& scenario, std::uint32_t uav_id, std::uint64_t seed,
                           const PolicySpec& spec);

// EXPECT_EQ (exact, ==) on every field.
void expect_same_kpi(const msg::LinkKpi& actual, const msg::LinkKpi& expected);

}  // namespace skylink::netsvc::testing
