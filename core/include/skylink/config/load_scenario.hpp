// Reads a scenario YAML file into a Scenario. Unknown keys, wrong types and unparsable
// values are collected as FieldErrors, never thrown one by one; range checks are the job of
// validate_scenario().
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "skylink/common/field_error.hpp"
#include "skylink/config/scenario.hpp"

namespace skylink {

struct ScenarioLoad {
  std::optional<Scenario> scenario;  // set when there were no errors
  FieldErrors errors;
};

// Keys missing from the file keep their defaults. Relative paths inside the file
// (network.cells_csv) are resolved against the file's directory.
ScenarioLoad load_scenario_file(const std::string& path);
ScenarioLoad load_scenario_text(const std::string& yaml_text, const std::string& base_dir = ".");

// The effective scenario as YAML, every key written, for logs and reproducibility. Numbers are
// written with enough digits to read back bit for bit: load_scenario_text(scenario_to_yaml(s))
// gives s again (a relative cells_csv comes back lexically normalised, "./a.csv" as "a.csv").
std::string scenario_to_yaml(const Scenario& scenario);

// The dotted path of every key a scenario file may hold ("network.isd_m", "uav.power.
// induced_power_W", ...), in file order.
std::vector<std::string> scenario_key_paths();

// Loads, validates and throws InputError with every problem found (load errors first, then
// range errors). For program edges.
Scenario load_valid_scenario(const std::string& path);

}  // namespace skylink
