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

TEST_F(CliExitCodes, GlobalFlagsWorkBeforeAndAfterTheCommand) {
  const std::string config = small_config();
  for (const auto& args : {std::vector<std::string>{"-q", "power", "--config", config},
                           std::vector<std::string>{"power", "-q", "--config", config},
                           std::vector<std::string>{"power", "--config", config, "--quiet"}}) {
    SCOPED_TRACE(args[0] + " " + args[1]);
    const CliResult r = run(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err.find("[info]"), std::string::npos) << r.err;  // -q: warnings and errors
    EXPECT_FALSE(r.out.empty());
  }
  EXPECT_NE(run({"power", "--config", config}).err.find("[info]"), std::string::npos);
  EXPECT_EQ(run({"power", "--version"}).exit_code, 0);
}

TEST_F(CliExitCodes, UnknownCommandIsNamedWithTheCommands) {
  for (const auto& args :
       {std::vector<std::string>{"bogus"}, std::vector<std::string>{"-q", "bogus", "--out", "x"}}) {
    const CliResult r = run(args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("skylink: unknown command 'bogus'; commands: probe, map, power, cells, "
                         "fly, sweep"),
              std::string::npos)
        << r.err;
  }
  const CliResult none = run({"-q"});
  EXPECT_EQ(none.exit_code, 2) << none.err;
  EXPECT_NE(none.err.find("no command given; commands: probe, map"), std::string::npos) << none.err;
}

TEST_F(CliExitCodes, RangeErrorsNameTheOptionTheValueAndTheRange) {
  const std::string config = small_config();
  struct Case {
    std::vector<std::string> args;
    const char* message;
  };
  for (const Case& c : {
           Case{{"fly", "--config", config, "--policy", "ucb", "--seed", "-1", "--out", file("f")},
                "--seed: got -1, allowed a whole number >= 0"},
           Case{{"fly", "--config", config, "--policy", "ucb", "--seed", "x", "--out", file("f")},
                "--seed: got x, allowed a whole number >= 0"},
           Case{{"sweep", "--config", config, "--param", "c", "--values", "1", "--runs", "-1",
                 "--out", file("s")},
                "--runs: got -1, allowed a whole number >= 0"},
       }) {
    SCOPED_TRACE(c.message);
    const CliResult r = run(c.args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("179769"), std::string::npos) << r.err;  // DBL_MAX in full
  }
}

}  // namespace
}  // namespace skylink::test
