// skylink: coverage and handover maps, link probes, UAV power and missions, offline.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "commands.hpp"

int main(int argc, char** argv) {
  auto logger = spdlog::stderr_color_mt("skylink");
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");

  CLI::App app{"skylink: radio link, handovers and energy of cellular-connected UAVs (offline)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "skylink 0.1.0");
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
    return app.exit(e) == 0 ? 0 : 2;
  }
  return exit_code;
}
