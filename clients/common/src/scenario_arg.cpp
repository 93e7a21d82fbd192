#include "skylink/client/scenario_arg.hpp"

#include <spdlog/spdlog.h>

#include "skylink/config/load_scenario.hpp"
#include "skylink/config/validate_scenario.hpp"

namespace skylink::client {

Scenario load_scenario_arg(const std::string& config_path) {
  if (config_path.empty()) {
    spdlog::info("config: none given, using the embedded paper scenario (paper Table I)");
    Scenario scenario;
    FieldErrors errors = validate_scenario(scenario);
    if (!errors.empty()) throw InputError(std::move(errors));
    return scenario;
  }
  Scenario scenario = load_valid_scenario(config_path);
  spdlog::info("config: {}", config_path);
  return scenario;
}

}  // namespace skylink::client
