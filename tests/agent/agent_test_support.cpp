#include "agent_test_support.hpp"

#include <fastrtps/attributes/LibrarySettingsAttributes.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>

#include "skylink/config/load_scenario.hpp"
#include "skylink/config/validate_scenario.hpp"
#include "skylink/mission/mission_world.hpp"

namespace skylink::agent::testing {

namespace {

// The service and the agents of these tests share one process. With Fast DDS's intra-process
// delivery a write runs the matched local reader's listener in the writer's thread, under the
// writer's locks; an agent and a service that both answer from their listeners then deadlock
// (each asynchronous writer's thread waits for the other's lock). Switched off before any
// participant exists, samples go through the transports and the listeners run on receive
// threads, as they do between the processes of a real deployment.
const bool kIntraprocessDeliveryOff = [] {
  eprosima::fastrtps::LibrarySettingsAttributes settings;
  settings.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
  eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(settings);
  return true;
}();

}  // namespace

const char* const kSmallScenarioYaml = R"(mission:
  path_length_m: 300
  segments: 6
  leg_length_m: 100
radio_map:
  enabled: false
)";

Scenario small_scenario() {
  ScenarioLoad load = load_scenario_text(kSmallScenarioYaml);
  if (!load.scenario) throw std::runtime_error(format_errors(load.errors));
  const FieldErrors errors = validate_scenario(*load.scenario);
  if (!errors.empty()) throw std::runtime_error(format_errors(errors));
  return *load.scenario;
}

MissionRun reference_run(const Scenario& scenario, const std::string& policy, std::uint64_t seed) {
  const MissionWorld world(scenario);
  Mission mission = world.make_mission(seed);
  auto p =
      make_policy(parse_policy_spec(policy), mission.plan().speeds_mps, scenario.learning, seed);
  const RewardFunction reward(scenario.learning, mission.plan().speeds_mps, world.power());
  auto sampler = world.make_exact_sampler();
  return run_mission(mission, *p, reward, *sampler);
}

std::string scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("skylink-agent-test-" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace skylink::agent::testing
