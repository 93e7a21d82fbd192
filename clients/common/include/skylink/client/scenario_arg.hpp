// The --config option shared by every command: a scenario YAML file, or the embedded
// paper scenario (deploy/config/paper.yaml holds the same values) when none is given.
#pragma once

#include <string>

#include "skylink/config/scenario.hpp"

namespace skylink::client {

// Loads and validates; throws InputError listing every bad field.
Scenario load_scenario_arg(const std::string& config_path);

}  // namespace skylink::client
