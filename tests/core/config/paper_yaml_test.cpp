// deploy/config/paper.yaml is the operator's reference scenario and docs/config.md its manual:
// the file must load cleanly, equal the struct defaults, spell out and comment every key, and
// the manual must describe every key.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <set>
#include <sstream>

#include "config_test_support.hpp"
#include "skylink/config/load_scenario.hpp"
#include "skylink/config/validate_scenario.hpp"

namespace skylink {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

void collect_leaf_paths(const YAML::Node& node, const std::string& prefix,
                        std::vector<std::string>& paths) {
  for (const auto& item : node) {
    const std::string path = prefix + item.first.Scalar();
    if (item.second.IsMap()) {
      collect_leaf_paths(item.second, path + ".", paths);
    } else {
      paths.push_back(path);
    }
  }
}

TEST(PaperYaml, LoadsWithoutErrors) {
  ScenarioLoad load = load_scenario_file(test::paper_yaml_path());
  ASSERT_TRUE(load.scenario.has_value()) << format_errors(load.errors);
  const FieldErrors errors = validate_scenario(*load.scenario);
  EXPECT_TRUE(errors.empty()) << format_errors(errors);
  EXPECT_NO_THROW(load_valid_scenario(test::paper_yaml_path()));
}

TEST(PaperYaml, EqualsTheStructDefaults) {
  ScenarioLoad load = load_scenario_file(test::paper_yaml_path());
  ASSERT_TRUE(load.scenario.has_value()) << format_errors(load.errors);
  test::expect_same_scenario(*load.scenario, Scenario{});
}

TEST(PaperYaml, SpellsOutEveryKeyInOrder) {
  std::vector<std::string> paths;
  collect_leaf_paths(YAML::LoadFile(test::paper_yaml_path()), "", paths);
  EXPECT_EQ(paths, scenario_key_paths());
}

TEST(PaperYaml, CommentsEveryKey) {
  std::istringstream lines(read_text(test::paper_yaml_path()));
  int keys = 0;
  for (std::string line; std::getline(lines, line);) {
    const auto first = line.find_first_not_of(' ');
    if (first == std::string::npos || line[first] == '#' || line.find(':') == std::string::npos) {
      continue;
    }
    ++keys;
    if (line.find(':') + 1 == line.size()) continue;  // a section header such as "network:"
    EXPECT_NE(line.find(" # "), std::string::npos) << "no comment on: " << line;
    EXPECT_NE(line.find('('), std::string::npos) << "no source on: " << line;
  }
  // 79 keys and 11 section headers (8 top-level sections, link.handover,
  // link.handover.rlf and uav.power).
  EXPECT_EQ(keys, 90);
}

TEST(ConfigDocs, DescribeEveryKey) {
  const std::string docs = read_text(SKYLINK_SOURCE_DIR "/docs/config.md");
  ASSERT_FALSE(docs.empty());
  for (const auto& key : scenario_key_paths()) {
    EXPECT_NE(docs.find("| `" + key + "` |"), std::string::npos)
        << "docs/config.md has no table row for " << key;
  }
}

}  // namespace
}  // namespace skylink
