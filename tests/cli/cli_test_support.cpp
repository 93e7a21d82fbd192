#include "cli_test_support.hpp"

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "skylink/common/csv.hpp"
#include "skylink/config/load_scenario.hpp"

namespace skylink::test {
namespace {

// Single-quoted for /bin/sh: every ' becomes '\''.
// (Appends only: GCC 12 gives a false -Wrestrict on some string concatenations, bug 105329.)
void append_quoted(std::string& command, const std::string& s) {
  command.push_back('\'');
  for (char c : s) {
    if (c == '\'') {
      command.append("'\\''");
    } else {
      command.push_back(c);
    }
  }
  command.push_back('\'');
}

}  // namespace

const char* const kSmallScenarioYaml = R"(network:
  area_m: [2000, 2000]
  isd_m: 1000
mission:
  path_length_m: 1000
  segments: 20
  leg_length_m: 300
)";

Scenario small_cli_scenario() {
  const ScenarioLoad load = load_scenario_text(kSmallScenarioYaml);
  if (!load.scenario) throw std::runtime_error(format_errors(load.errors));
  return *load.scenario;
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::vector<std::string>> parse_csv_text(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) rows.push_back(split_csv_line(line));
  return rows;
}

std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& path) {
  return parse_csv_text(read_text(path));
}

bool is_png(const std::filesystem::path& path) {
  return read_text(path).rfind("\x89PNG\r\n\x1a\n", 0) == 0;
}

double number(const std::string& field) {
  const auto v = parse_csv_number(field);
  EXPECT_TRUE(v.has_value()) << "not a number: '" << field << "'";
  return v.value_or(0.0);
}

void CliTest::SetUp() {
  std::string pattern = (std::filesystem::temp_directory_path() / "skylink-cli-XXXXXX").string();
  ASSERT_NE(mkdtemp(pattern.data()), nullptr);
  dir_ = pattern;
}

void CliTest::TearDown() {
  std::error_code ec;
  if (!dir_.empty()) std::filesystem::remove_all(dir_, ec);
}

std::string CliTest::write(const std::string& name, const std::string& text) const {
  std::ofstream out(path(name), std::ios::binary);
  out << text;
  return file(name);
}

std::string CliTest::fake_gnuplot_dir(const std::string& body) const {
  std::filesystem::create_directories(path("fake-bin"));
  const std::string gnuplot = write("fake-bin/gnuplot", "#!/bin/sh\n" + body + "\n");
  std::filesystem::permissions(gnuplot, std::filesystem::perms::owner_all);
  return file("fake-bin");
}

CliResult CliTest::run(const std::vector<std::string>& args,
                       const std::vector<std::string>& env) const {
  // In the test folder, so that a file a command creates by mistake is found and removed.
  std::string command = "cd ";
  append_quoted(command, dir_.string());
  // The radio map disk cache goes to the test folder, not the user's cache.
  command.append(" && XDG_CACHE_HOME=");
  append_quoted(command, file("cache"));
  for (const std::string& e : env) {
    const std::size_t eq = e.find('=');
    command.push_back(' ');
    command.append(e.substr(0, eq + 1));
    append_quoted(command, e.substr(eq + 1));
  }
  command.push_back(' ');
  append_quoted(command, SKYLINK_CLI);
  for (const std::string& a : args) {
    command.push_back(' ');
    append_quoted(command, a);
  }
  const std::string out = file(".stdout"), err = file(".stderr");
  command.append(" >");
  append_quoted(command, out);
  command.append(" 2>");
  append_quoted(command, err);
  command.append(" </dev/null");
  const int status = std::system(command.c_str());
  CliResult r;
  r.exit_code = status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  return r;
}

}  // namespace skylink::test
