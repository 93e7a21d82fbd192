// Scenario files in, FieldErrors out. Nothing here throws past the public functions: yaml-cpp
// exceptions become errors naming the file, so a bad file is reported, never a crash.
#include "skylink/config/load_scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "section_reader.hpp"
#include "skylink/config/validate_scenario.hpp"
#include "yaml_document.hpp"
#include "yaml_text.hpp"

namespace skylink {

namespace {

using config_detail::SectionReader;

// Collects the top-level section names, for the message when the document is not a map.
struct SectionNames {
  std::string text;
  template <class Section>
  void section(const char* key, Section&) {
    if (!text.empty()) text += ", ";
    text += key;
  }
};

std::string section_names() {
  SectionNames names;
  Scenario scenario;
  config_detail::visit_fields(scenario, names);
  return names.text;
}

// Resolves network.cells_csv against the directory of the scenario file.
void resolve_paths(Scenario& scenario, const std::string& base_dir) {
  auto& csv = scenario.network.cells_csv;
  if (csv.empty()) return;
  const std::filesystem::path path(csv);
  if (path.is_relative())
    csv = (std::filesystem::path(base_dir) / path).lexically_normal().string();
}

// What reading a scenario gave: the errors, and whether the text was a scenario map at all
// (if not, there is nothing to validate).
struct ReadResult {
  FieldErrors errors;
  bool map_read = false;
};

// Parses and reads `text`; `scenario` keeps defaults where the text has errors. `source` names
// the text in syntax errors (the file name, or "<text>").
ReadResult read_scenario(const std::string& text, const std::string& base_dir,
                         const std::string& source, Scenario& scenario) {
  ReadResult result;
  FieldErrors& errors = result.errors;
  const std::optional<YAML::Node> document =
      config_detail::parse_single_document(text, source, errors);
  if (!document) return result;
  // An empty file, or one of only comments, is the all-defaults scenario.
  const YAML::Node& root = *document;
  if (!root.IsNull() && !root.IsMap()) {
    errors.push_back(FieldError{source, config_detail::node_text(root),
                                "a map of sections: " + section_names()});
    return result;
  }
  SectionReader reader(root, "", errors);
  config_detail::visit_fields(scenario, reader);
  reader.report_unknown_keys();
  resolve_paths(scenario, base_dir);
  result.map_read = true;
  return result;
}

ScenarioLoad finish(Scenario scenario, FieldErrors errors) {
  ScenarioLoad load;
  if (errors.empty()) load.scenario = std::move(scenario);
  load.errors = std::move(errors);
  return load;
}

// Reads the whole file, or says why not.
std::optional<std::string> read_file(const std::string& path, FieldErrors& errors) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    const bool exists = std::filesystem::exists(path, ec);
    errors.push_back(
        FieldError{path, exists ? "not a regular file" : "no such file", "a readable YAML file"});
    return std::nullopt;
  }
  // A scenario is a few kilobytes; refusing giant files keeps a wrong path from exhausting memory.
  constexpr std::uintmax_t kMaxFileBytes = 16u << 20;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxFileBytes) {
    std::string value = std::to_string(size);  // appended: GCC 12 -Wrestrict on operator+
    value += " bytes";
    errors.push_back(FieldError{path, std::move(value), "a file of at most 16 MiB"});
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in.good() && !in.eof()) {
    errors.push_back(FieldError{path, "unreadable", "a readable YAML file"});
    return std::nullopt;
  }
  return text.str();
}

// Loads the file into `scenario` (defaults where it has errors).
ReadResult read_scenario_file(const std::string& path, Scenario& scenario) {
  ReadResult result;
  try {
    const auto text = read_file(path, result.errors);
    if (!text) return result;
    const std::filesystem::path dir = std::filesystem::path(path).parent_path();
    return read_scenario(*text, dir.empty() ? std::string(".") : dir.string(), path, scenario);
  } catch (const std::exception& e) {
    // Out of memory or a filesystem error: still a report, not a crash.
    result.errors.push_back(FieldError{path, e.what(), "a readable YAML file"});
    result.map_read = false;
  }
  return result;
}

}  // namespace

ScenarioLoad load_scenario_file(const std::string& path) {
  Scenario scenario;
  ReadResult read = read_scenario_file(path, scenario);
  return finish(std::move(scenario), std::move(read.errors));
}

ScenarioLoad load_scenario_text(const std::string& yaml_text, const std::string& base_dir) {
  Scenario scenario;
  ReadResult read;
  try {
    read = read_scenario(yaml_text, base_dir, "<text>", scenario);
  } catch (const std::exception& e) {
    read.errors.push_back(FieldError{"<text>", e.what(), "readable YAML text"});
  }
  return finish(std::move(scenario), std::move(read.errors));
}

Scenario load_valid_scenario(const std::string& path) {
  Scenario scenario;
  ReadResult read = read_scenario_file(path, scenario);
  // Fields with load errors kept their defaults, so validating anyway adds only real range
  // problems: the operator sees every error of the file in one run.
  if (read.map_read) {
    FieldErrors range_errors = validate_scenario(scenario);
    read.errors.insert(read.errors.end(), range_errors.begin(), range_errors.end());
  }
  if (!read.errors.empty()) throw InputError(std::move(read.errors));
  return scenario;
}

}  // namespace skylink
