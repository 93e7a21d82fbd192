// skylink-monitor: watches a Skylink fleet from outside, as any integrator would, through the
// DDS topics alone and read-only (docs/monitor.md):
//   list   topics with their writers and readers, UAVs by state
//   echo   one UAV's KPI stream (YAML, or NDJSON with --json)
//   hz     KPI and command rates
//   top    the fleet as a terminal table
//   serve  the live fleet map in a web browser
// SIGINT/SIGTERM stop it; the exit code is then 128 + signal.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>

#include "skylink/client/stop_signals.hpp"
#include "skylink/client/version.hpp"
#include "skylink/monitor/commands.hpp"
#include "skylink/monitor/top_table.hpp"

namespace {

constexpr const char* kKpiBudgetHelp =
    "KPIs per second the monitor asks for at most; above it the service sends one per-UAV KPI "
    "in N (and every done one), N adapted; 0 = every KPI";

}  // namespace

int main(int argc, char** argv) {
  using namespace skylink::monitor;
  StopFlag stop;
  skylink::client::take_stop_signals([&stop](int sig) { stop.stop(sig); });
  spdlog::set_default_logger(spdlog::stderr_color_mt("monitor"));
  spdlog::set_pattern("[%H:%M:%S.%e] [%n] [%^%l%$] %v");

  CLI::App app{"skylink-monitor: watch a Skylink fleet over DDS, read-only"};
  app.set_version_flag("--version", std::string("skylink-monitor ") + skylink::client::kVersion);
  app.require_subcommand(1);
  MonitorArgs common;
  add_monitor_options(app, common);
  bool quiet = false;
  app.add_flag("-q,--quiet", quiet, "Log warnings and errors only");

  ListArgs list;
  CLI::App* list_cmd =
      app.add_subcommand("list", "Topics, their writers and readers, UAVs by state");
  list_cmd->add_option("--wait-s", list.wait_s, "Gather discovery and statuses this long, s")
      ->capture_default_str();
  list_cmd->add_flag("--json", list.json, "One JSON object instead of the tables");

  EchoArgs echo;
  CLI::App* echo_cmd = app.add_subcommand("echo", "One UAV's KPI stream, until its last segment");
  echo_cmd->add_option("--uav", echo.uav_id, "The uav_id to follow")->required();
  echo_cmd->add_flag("--json", echo.json, "One JSON object per KPI and line (NDJSON)");
  echo_cmd->add_option("--count", echo.count, "Stop after this many KPIs");
  echo_cmd->add_option("--timeout-s", echo.timeout_s, "Give up after this long without a KPI, s")
      ->capture_default_str();

  HzArgs hz;
  CLI::App* hz_cmd = app.add_subcommand("hz", "KPI and command rates of the fleet");
  hz_cmd->add_option("--period-s", hz.period_s, "Between reports, s")->capture_default_str();
  hz_cmd->add_option("--window-s", hz.window_s, "Rates over this window, s")->capture_default_str();
  hz_cmd->add_option("--count", hz.count, "Stop after this many reports");

  TopArgs top;
  CLI::App* top_cmd = app.add_subcommand("top", "The fleet as a table, refreshed in place");
  top_cmd->add_option("--sort", top.sort, std::string("Order of the rows: ") + kTopSortChoices)
      ->capture_default_str();
  top_cmd->add_option("--rows", top.rows, "UAV rows shown")->capture_default_str();
  top_cmd->add_option("--period-s", top.period_s, "Between refreshes, s")->capture_default_str();
  top_cmd->add_flag("--once", top.once, "Print once after --wait-s, plain, and exit");
  top_cmd->add_option("--wait-s", top.wait_s, "With --once: gather this long first, s")
      ->capture_default_str();
  top_cmd
      ->add_option("--disconnected-rho-d", top.disconnected_rho_d,
                   "A flying UAV whose latest segment's rho_D is at least this shows as "
                   "disconnected, [0, 1]")
      ->capture_default_str();
  top_cmd->add_option("--kpi-budget", top.kpi_budget_per_s, kKpiBudgetHelp)->capture_default_str();

  ServeArgs serve;
  CLI::App* serve_cmd = app.add_subcommand("serve", "The live fleet map in a web browser");
  serve_cmd->add_option("--http", serve.http, "ADDRESS:PORT to serve the page on")
      ->capture_default_str();
  serve_cmd->add_option("--http-threads", serve.threads, "Viewers served at once, 1..256")
      ->capture_default_str();
  serve_cmd->add_option("--config", serve.config,
                        "Scenario YAML of the coverage map (default: the paper's scenario)");
  serve_cmd->add_option("--altitude-m", serve.altitude_m,
                        "Altitude of the coverage map, (22.5, 300] m (default: uav.altitude_m)");
  serve_cmd
      ->add_option("--map-step-m", serve.map_step_m, "Grid step of the coverage map, [5, 500] m")
      ->capture_default_str();
  serve_cmd->add_option("--kpi-budget", serve.kpi_budget_per_s, kKpiBudgetHelp)
      ->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitBadInput;
  }
  if (quiet) spdlog::set_level(spdlog::level::warn);
  if (*list_cmd) return run_list(common, list, stop);
  if (*echo_cmd) return run_echo(common, echo, stop);
  if (*hz_cmd) return run_hz(common, hz, stop);
  if (*top_cmd) return run_top(common, top, stop);
  return run_serve(common, serve, stop);
}
