// The documented exit codes (docs/cli.md): 0 done, 1 failed while running, 2 bad input. Bad
// command lines are bad input too, whichever layer notices them.
#include <gtest/gtest.h>

#include "cli_test_support.hpp"

namespace skylink::test {
namespace {

class CliExitCodes : public CliTest {};

TEST_F(CliExitCodes, CommandLineErrorsAreBadInput) {
  const std::string config = small_config();
  struct Case {
    const char* what;
    std::vector<std::string> args;
  };
  for (const Case& c : {
           Case{"a number that does not parse",
                {"sweep", "--config", config, "--param", "c", "--values", "1", "--runs", "abc",
                 "--out", file("s"), "--no-plot"}},
           Case{"an unknown option",
                {"fly", "--config", config, "--policy", "ucb", "--out", file("f"), "--bogus"}},
           Case{"a missing required option", {"probe", "--config", config}},
       }) {
    SCOPED_TRACE(c.what);
    const CliResult r = run(c.args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_FALSE(r.err.empty());
  }
}

TEST_F(CliExitCodes, HelpAndVersionSucceed) {
  EXPECT_EQ(run({"--version"}).exit_code, 0);
  EXPECT_EQ(run({"fly", "--help"}).exit_code, 0);
}

}  // namespace
}  // namespace skylink::test
