// skylink: coverage and handover maps, link probes, UAV power and missions, offline.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <cstdio>

#include "commands.hpp"
#include "skylink/client/version.hpp"

namespace {

// "probe, map, power, cells, fly, sweep", in the order --help lists them.
std::string command_names(const CLI::App& app) {
  std::string names;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    names += (names.empty() ? "" : ", ") + sub->get_name();
  }
  return names;
}

// The first word on the command line that is no option and no command: a misspelt command.
std::string unknown_command(const CLI::App& app) {
  for (const std::string& arg : app.remaining()) {
    if (!arg.empty() && arg[0] != '-') return arg;
  }
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  auto logger = spdlog::stderr_color_mt("skylink");
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");

  CLI::App app{"skylink: radio link, handovers and energy of cellular-connected UAVs (offline)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("skylink ") + skylink::client::kVersion);
  // The options of skylink itself (-q) are also taken after the command: `skylink map -q`.
  app.fallthrough();
  bool quiet = false;
  app.add_flag("-q,--quiet", quiet, "Log warnings and errors only");
  app.parse_complete_callback([&] {
    if (quiet) spdlog::set_level(spdlog::level::warn);
  });

  int exit_code = 0;
  skylink::cli::add_probe_command(app, exit_code);
  skylink::cli::add_map_command(app, exit_code);
  skylink::cli::add_power_command(app, exit_code);
  skylink::cli::add_cells_command(app, exit_code);
  skylink::cli::add_fly_command(app, exit_code);
  skylink::cli::add_sweep_command(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; any other command-line error is bad input: exit 2.
    if (app.get_subcommands().empty() && e.get_exit_code() != 0) {
      const std::string word = unknown_command(app);
      if (!word.empty()) {
        std::fprintf(stderr, "skylink: unknown command '%s'; commands: %s\n", word.c_str(),
                     command_names(app).c_str());
      } else {
        std::fprintf(stderr, "skylink: no command given; commands: %s\n",
                     command_names(app).c_str());
      }
      std::fprintf(stderr, "Run with --help for more information.\n");
      return 2;
    }
    return app.exit(e) == 0 ? 0 : 2;
  }
  return exit_code;
}
