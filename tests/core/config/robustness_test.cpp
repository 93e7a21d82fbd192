// No input crashes the loader or escapes it as an exception: hostile YAML, random bytes and
// random corruptions of paper.yaml all end as a scenario or as errors, never both, never neither.
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "config_test_support.hpp"
#include "skylink/config/load_scenario.hpp"
#include "skylink/config/validate_scenario.hpp"

namespace skylink {
namespace {

using namespace std::string_literals;

void expect_clean_outcome(const std::string& text) {
  ScenarioLoad load;
  ASSERT_NO_THROW(load = load_scenario_text(text)) << text;
  EXPECT_NE(load.scenario.has_value(), !load.errors.empty()) << text;
  if (load.scenario) {
    EXPECT_NO_THROW(validate_scenario(*load.scenario));
    EXPECT_NO_THROW(scenario_to_yaml(*load.scenario));
  }
}

TEST(LoadRobustness, HostileYaml) {
  const std::vector<std::string> inputs = {"[",
                                           "{",
                                           "}",
                                           ":",
                                           "::",
                                           "- - -",
                                           "\t",
                                           "\"",
                                           "'",
                                           "&a [*a]",
                                           "*undefined_alias",
                                           "network: &n {isd_m: 1}\nantenna: *n\n",
                                           "!!binary aGVsbG8=",
                                           "? [a, b]\n: c\n",
                                           "network:\n  ? [x]\n  : 1\n",
                                           "<<: {network: {}}\n",
                                           "network: !custom {isd_m: 1}\n",
                                           "%YAML 1.2\n---\nnetwork: {}\n",
                                           "...\n",
                                           "---\n---\n",
                                           "network:\n  area_m: [[1], {}]\n",
                                           "uav:\n  power:\n    power:\n      power: 1\n",
                                           "network:\0  isd_m: 1\n"s,
                                           "\xff\xfe\x00n\x00"s,
                                           "network: {isd_m: 1e999999}\n",
                                           "mission:\n  seed: 0x10\n",
                                           "network:\n  isd_m: -.inf\n  prb_total: -2147483648\n"};
  for (const auto& input : inputs) expect_clean_outcome(input);
}

TEST(LoadRobustness, DeepNesting) {
  // yaml-cpp refuses documents nested deeper than 2000 levels instead of overflowing the stack.
  expect_clean_outcome(std::string(100'000, '['));
  expect_clean_outcome("network: " + std::string(1'500, '[') + std::string(1'500, ']') + "\n");
}

TEST(LoadRobustness, AliasExplosionIsNotExpanded) {
  // Each alias level doubles the rendered size; the error text must stay short and quick.
  std::string text = "a0: &a0 [1, 1]\n";
  for (int i = 1; i <= 40; ++i) {
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on long operator+ chains.
    const std::string name = std::to_string(i);
    const std::string previous = std::to_string(i - 1);
    text.append("a").append(name).append(": &a").append(name);
    text.append(" [*a").append(previous).append(", *a").append(previous).append("]\n");
  }
  ScenarioLoad load = load_scenario_text(text);
  EXPECT_FALSE(load.scenario.has_value());
  EXPECT_EQ(load.errors.size(), 41u);  // 41 unknown top-level keys
  for (const auto& error : load.errors) EXPECT_LE(error.value.size(), 90u);
}

TEST(LoadRobustness, RandomBytes) {
  std::mt19937 random(20240613);  // fixed seed: the same inputs every run
  std::uniform_int_distribution<int> length(0, 300);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int trial = 0; trial < 300; ++trial) {
    std::string text(static_cast<std::size_t>(length(random)), '\0');
    for (auto& c : text) c = static_cast<char>(byte(random));
    expect_clean_outcome(text);
  }
}

TEST(LoadRobustness, CorruptedPaperYaml) {
  std::ifstream in(test::paper_yaml_path());
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string paper = buffer.str();
  ASSERT_FALSE(paper.empty());
  std::mt19937 random(7);  // fixed seed
  std::uniform_int_distribution<std::size_t> position(0, paper.size() - 1);
  const std::string alphabet = " \t\n:-[]{},#&*!|>'\"%@`?0123456789.eE+";
  std::uniform_int_distribution<std::size_t> pick(0, alphabet.size() - 1);
  for (int trial = 0; trial < 300; ++trial) {
    std::string text = paper;
    for (int edit = 0; edit < 3; ++edit) text[position(random)] = alphabet[pick(random)];
    expect_clean_outcome(text);
  }
}

}  // namespace
}  // namespace skylink
