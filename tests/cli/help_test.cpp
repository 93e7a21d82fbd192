// `skylink --help` and each subcommand's --help succeed and list their options.
#include <gtest/gtest.h>

#include <map>

#include "cli_test_support.hpp"

namespace skylink::test {
namespace {

class CliHelp : public CliTest {};

TEST_F(CliHelp, TopLevelListsEverySubcommand) {
  const CliResult r = run({"--help"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const char* sub :
       {"probe", "map", "power", "cells", "fly", "sweep", "--quiet", "--version"}) {
    EXPECT_NE(r.out.find(sub), std::string::npos) << sub << " missing from:\n" << r.out;
  }
}

TEST_F(CliHelp, EverySubcommandListsItsOptions) {
  const std::map<std::string, std::vector<std::string>> options{
      {"probe", {"--config", "--points", "--out"}},
      {"map", {"--config", "--height", "--step", "--extent", "--out", "--threads", "--no-plot"}},
      {"power", {"--config", "--out"}},
      {"cells", {"--config", "--out"}},
      {"fly", {"--config", "--policy", "--seed", "--out", "--no-plot", "--exact"}},
      {"sweep",
       {"--config", "--param", "--values", "--runs", "--weights", "--policies", "--threads",
        "--out", "--no-plot"}}};
  for (const auto& [sub, names] : options) {
    SCOPED_TRACE(sub);
    const CliResult r = run({sub, "--help"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    for (const std::string& name : names) {
      EXPECT_NE(r.out.find(name), std::string::npos) << name << " missing from:\n" << r.out;
    }
  }
}

TEST_F(CliHelp, NoSubcommandIsAnError) {
  const CliResult r = run({});
  EXPECT_NE(r.exit_code, 0);
}

}  // namespace
}  // namespace skylink::test
