// Output folders and files of the command-line programs.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "skylink/config/scenario.hpp"

namespace skylink::client {

// Creates dir (and parents); throws std::runtime_error naming the folder if it cannot.
void ensure_directory(const std::string& dir);

// Writes text to a file; throws std::runtime_error naming the file if it cannot.
void write_text_file(const std::string& path, const std::string& text);

void write_json_file(const std::string& path, const nlohmann::json& json);

// The effective scenario as YAML beside the results, so every run can be reproduced.
void write_effective_scenario(const std::string& dir, const Scenario& scenario);

}  // namespace skylink::client
