// Writes the effective scenario in the layout of deploy/config/paper.yaml: sections in file
// order, two-space indents, lists in flow style, numbers in the shortest text that reads back
// to the same double.
#include <algorithm>
#include <array>
#include <cctype>

#include "number_text.hpp"
#include "scenario_fields.hpp"
#include "skylink/config/load_scenario.hpp"
#include "yaml_text.hpp"

namespace skylink {

namespace {

using config_detail::format_double;

// Identifier-like strings stay plain (layout: hex); anything else is quoted, including the
// words other YAML readers would take for booleans or null.
std::string string_text(const std::string& value) {
  constexpr std::array<std::string_view, 10> kReserved{"true", "false", "null", "yes", "no",
                                                       "on",   "off",   "y",    "n",   "nan"};
  const bool identifier =
      !value.empty() && std::isalpha(static_cast<unsigned char>(value.front())) &&
      std::all_of(value.begin(), value.end(),
                  [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
  std::string lower = value;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](char c) {
    return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  });
  const bool reserved = std::find(kReserved.begin(), kReserved.end(), lower) != kReserved.end();
  return identifier && !reserved ? value : config_detail::quote_yaml(value);
}

template <class Range>
std::string list_text(const Range& values) {
  std::string text = "[";
  for (const double value : values) {
    if (text.size() > 1) text += ", ";
    text += format_double(value);
  }
  return text + "]";
}

class YamlWriter {
 public:
  YamlWriter(std::string& out, std::size_t indent) : out_(out), indent_(indent) {}

  void field(const char* key, const double& value) { line(key, format_double(value)); }
  void field(const char* key, const int& value) { line(key, std::to_string(value)); }
  void field(const char* key, const std::uint64_t& value) { line(key, std::to_string(value)); }
  void field(const char* key, const bool& value) { line(key, value ? "true" : "false"); }
  void field(const char* key, const std::string& value) { line(key, string_text(value)); }
  void field(const char* key, const std::vector<double>& values) { line(key, list_text(values)); }
  template <std::size_t N>
  void field(const char* key, const std::array<double, N>& values) {
    line(key, list_text(values));
  }

  template <class Section>
  void section(const char* key, Section& config) {
    if (indent_ == 0 && !out_.empty()) out_ += '\n';  // a blank line between top-level sections
    out_.append(indent_, ' ');
    out_ += key;
    out_ += ":\n";
    YamlWriter nested(out_, indent_ + 2);
    config_detail::visit_fields(config, nested);
  }

 private:
  void line(const char* key, const std::string& value) {
    out_.append(indent_, ' ');
    out_ += key;
    out_ += ": ";
    out_ += value;
    out_ += '\n';
  }

  std::string& out_;
  std::size_t indent_;
};

}  // namespace

std::string scenario_to_yaml(const Scenario& scenario) {
  Scenario copy = scenario;  // visit_fields walks mutable structs; the writer only reads
  std::string body;
  YamlWriter writer(body, 0);
  config_detail::visit_fields(copy, writer);
  return "# Skylink scenario: every key with its effective value.\n" + body;
}

}  // namespace skylink
