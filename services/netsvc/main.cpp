// skylink-netsvc: the network-side service. Validates UAV registrations, flies every accepted
// UAV's mission segment by segment with core at the commanded speeds, and publishes one
// LinkKpi per segment (docs/dds.md, "Service"). SIGINT / SIGTERM stop it cleanly (exit 0).
#include <fmt/core.h>
#include <spdlog/spdlog.h>

#include <csignal>
#include <exception>

#include "skylink/config/load_scenario.hpp"
#include "skylink/netsvc/command_line.hpp"
#include "skylink/netsvc/loggers.hpp"
#include "skylink/netsvc/network_service.hpp"

namespace {

constexpr int kExitConfig = 2;
constexpr int kExitRuntime = 1;

// SIGINT and SIGTERM are blocked in every thread (set before any thread starts) and taken
// by sigwait in main: no work in a signal handler.
sigset_t stop_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace skylink;
  CLI::App app{
      "skylink-netsvc: computes the radio link KPIs of every registered UAV over DDS and flies "
      "its mission at the speeds its agent commands"};
  netsvc::CommandLine command_line;
  netsvc::add_command_line(app, command_line);
  CLI11_PARSE(app, argc, argv);

  const auto level = spdlog::level::from_str(command_line.log_level);
  if (level == spdlog::level::off && command_line.log_level != "off") {
    fmt::print(stderr,
               "skylink-netsvc: --log-level: got {}, allowed trace, debug, info, warn, "
               "error, critical or off\n",
               command_line.log_level);
    return kExitConfig;
  }
  netsvc::NetsvcConfig config;
  try {
    config = netsvc::resolve_config(command_line);
  } catch (const InputError& e) {
    fmt::print(stderr, "skylink-netsvc: invalid configuration:\n{}\n", e.what());
    return kExitConfig;
  }
  if (command_line.print_config) {
    fmt::print("{}\n{}\n", scenario_to_yaml(config.scenario),
               netsvc::service_config_to_yaml(config.service));
    return 0;
  }
  netsvc::set_log_level(level);
  spdlog::set_level(level);

  const sigset_t signals = stop_signals();
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  auto log = netsvc::logger(netsvc::kNetsvcLog);
  try {
    netsvc::NetworkService service(config);
    service.configure();
    service.activate();
    log->info("ready: domain={} (SIGINT or SIGTERM to stop)", config.service.domain_id);
    int signal_number = 0;
    sigwait(&signals, &signal_number);
    log->info("signal={}: stopping", signal_number == SIGINT ? "SIGINT" : "SIGTERM");
    service.deactivate();
    service.shutdown();
  } catch (const InputError& e) {
    log->error("invalid configuration:\n{}", e.what());
    return kExitConfig;
  } catch (const std::exception& e) {
    log->error("{}", e.what());
    return kExitRuntime;
  }
  return 0;
}
