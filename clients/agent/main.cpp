// skylink-agent: one process flying one or many UAVs against skylink-netsvc over DDS.
// SIGINT/SIGTERM stop it cleanly: what is finished is written, the exit code is 128 + signal.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <atomic>
#include <mutex>

#include "skylink/agent/agent_app.hpp"
#include "skylink/client/stop_signals.hpp"
#include "skylink/client/version.hpp"

namespace {

std::mutex g_fleet_mutex;  // guards g_fleet: stop() never races the fleet's destruction
skylink::agent::FleetAgent* g_fleet = nullptr;
std::atomic<int> g_signal{0};

}  // namespace

int main(int argc, char** argv) {
  skylink::client::take_stop_signals([](int sig) {
    const std::lock_guard lock(g_fleet_mutex);
    g_signal = sig;
    if (g_fleet != nullptr) g_fleet->stop(sig);
  });

  auto logger = spdlog::stderr_color_mt("agent");
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("[%H:%M:%S.%e] [%n] [%^%l%$] %v");

  CLI::App app{"skylink-agent: UAV agents that learn their speed from skylink-netsvc's KPIs"};
  app.set_version_flag("--version", std::string("skylink-agent ") + skylink::client::kVersion);
  skylink::agent::AgentArgs args;
  skylink::agent::add_agent_options(app, args);
  bool quiet = false, verbose = false;
  app.add_flag("-q,--quiet", quiet, "Log warnings and errors only");
  app.add_flag("-v,--verbose", verbose, "Log every UAV's events (debug)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : skylink::agent::kExitBadInput;
  }
  if (quiet) spdlog::set_level(spdlog::level::warn);
  if (verbose) spdlog::set_level(spdlog::level::debug);

  return skylink::agent::run_agent(args, [](skylink::agent::FleetAgent* fleet) {
    const std::lock_guard lock(g_fleet_mutex);
    g_fleet = fleet;
    if (fleet != nullptr && g_signal != 0) fleet->stop(g_signal);  // a signal came first
  });
}
