// Reads one YAML map into one config struct, collecting every problem as a FieldError: wrong
// types, lists of the wrong length, duplicate keys and keys the struct does not have. It is the
// visitor that visit_fields() walks; range checks are validate_scenario()'s job.
#pragma once

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scenario_fields.hpp"
#include "skylink/common/field_error.hpp"

namespace skylink::config_detail {

class SectionReader {
 public:
  // `node` is the section's map (a null node reads as an empty map); `path` is its dotted
  // path, "" for the top level. Errors are appended to `errors`.
  SectionReader(const YAML::Node& node, std::string path, FieldErrors& errors);

  // A missing key leaves `value` untouched; a bad one leaves it untouched and adds an error.
  void field(const char* key, double& value);
  void field(const char* key, int& value);
  void field(const char* key, std::uint64_t& value);
  void field(const char* key, bool& value);
  void field(const char* key, std::string& value);
  void field(const char* key, std::vector<double>& values);

  template <std::size_t N>
  void field(const char* key, std::array<double, N>& values) {
    std::vector<double> read;
    if (read_list(key, N, read)) std::copy(read.begin(), read.end(), values.begin());
  }

  template <class Section>
  void section(const char* key, Section& config) {
    const YAML::Node* node = claim(key);
    if (node == nullptr) return;
    if (!node->IsMap() && !node->IsNull()) {
      fail(child_path(key), *node, "a map of " + child_path(key) + " keys");
      return;
    }
    SectionReader reader(*node, child_path(key), errors_);
    visit_fields(config, reader);
    reader.report_unknown_keys();
  }

  // Call after the visit: every key of the map that no field() or section() asked for.
  void report_unknown_keys();

 private:
  struct Entry {
    std::string key;
    YAML::Node value;
    bool claimed = false;
  };

  // Records `key` as known and returns its node, or nullptr when the map lacks it.
  const YAML::Node* claim(std::string_view key);
  // The text of a plain (unquoted) scalar; otherwise adds an error asking for `allowed`.
  std::optional<std::string> plain_scalar(const YAML::Node& node, const std::string& path,
                                          const std::string& allowed);
  std::optional<double> number(const YAML::Node& node, const std::string& path);
  bool read_list(const char* key, std::optional<std::size_t> length, std::vector<double>& out);
  std::string child_path(std::string_view key) const;
  void fail(std::string field, const YAML::Node& value, std::string allowed);

  std::string path_;
  FieldErrors& errors_;
  std::vector<Entry> entries_;
  std::vector<std::string> known_keys_;
};

}  // namespace skylink::config_detail
