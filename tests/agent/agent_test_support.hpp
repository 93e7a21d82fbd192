// Shared by the agent tests: the small scenario (a 300 m path in 6 segments), the reference
// run of core's run_mission, and scratch folders.
#pragma once

#include <cstdint>
#include <string>

#include "skylink/config/scenario.hpp"
#include "skylink/mission/mission_runner.hpp"
#include "skylink/mission/policy_spec.hpp"

namespace skylink::agent::testing {

// YAML of the small scenario: the paper's, with a 300 m path of 6 segments and 100 m legs
// (so paths turn), radio map off (the exact model, as `skylink fly` uses).
extern const char* const kSmallScenarioYaml;
Scenario small_scenario();

// `skylink fly` with this scenario, seed and policy: core's run_mission on the exact sampler.
MissionRun reference_run(const Scenario& scenario, const std::string& policy, std::uint64_t seed);

// A fresh, empty folder for this test process, removed first if it exists.
std::string scratch_dir(const std::string& name);

}  // namespace skylink::agent::testing
