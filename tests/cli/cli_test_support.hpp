// Helpers of the end-to-end tests of the `skylink` command-line tool: run the built binary in
// a fresh folder per test, read back what it wrote.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "skylink/config/scenario.hpp"

namespace skylink::test {

struct CliResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr (the log)
};

// A 2 km x 2 km area (ISD 1 km) and a 1 km mission of 20 segments, as YAML and as loaded.
extern const char* const kSmallScenarioYaml;
Scenario small_cli_scenario();

std::string read_text(const std::filesystem::path& path);
// Lines split at commas (no quoting, as Skylink writes them); the header is row 0.
std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& path);
std::vector<std::vector<std::string>> parse_csv_text(const std::string& text);
// The file starts with the 8-byte PNG signature.
bool is_png(const std::filesystem::path& path);
// The number in a CSV field, which must parse completely.
double number(const std::string& field);

// Each test gets its own temporary folder, removed afterwards.
class CliTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;

  std::filesystem::path path(const std::string& name) const { return dir_ / name; }
  std::string file(const std::string& name) const { return path(name).string(); }
  // Writes text to a file in the test folder and returns its path.
  std::string write(const std::string& name, const std::string& text) const;
  std::string small_config() const { return write("small.yaml", kSmallScenarioYaml); }

  // Runs `skylink args...` in the test folder, with stdout and stderr captured and
  // XDG_CACHE_HOME set to the folder's "cache", where the radio map disk cache then lives.
  // `env` ("NAME=value") is set for that run too, e.g. a PATH without gnuplot.
  CliResult run(const std::vector<std::string>& args,
                const std::vector<std::string>& env = {}) const;
  // A folder of the test holding one executable `gnuplot`, a shell script with that body.
  std::string fake_gnuplot_dir(const std::string& body) const;

 private:
  std::filesystem::path dir_;
};

}  // namespace skylink::test
