// The skylink-monitor commands (docs/monitor.md). Each joins the data space read-only, does its
// job and returns the process's exit code (monitor_options.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "skylink/common/field_error.hpp"
#include "skylink/monitor/monitor_options.hpp"
#include "skylink/monitor/stop_flag.hpp"

namespace skylink::monitor {

struct ListArgs {
  double wait_s = 2.0;  // [s] discovery and statuses are gathered this long, then printed
  bool json = false;
};

struct EchoArgs {
  std::uint32_t uav_id = 0;
  bool json = false;
  std::optional<std::uint32_t> count;  // stop after this many KPIs (default: the done one)
  double timeout_s = 60.0;             // [s] give up after this long without a KPI
};

struct HzArgs {
  double period_s = 1.0;               // [s] between reports
  double window_s = 10.0;              // [s] rates are taken over this window
  std::optional<std::uint32_t> count;  // stop after this many reports (default: never)
};

struct TopArgs {
  std::string sort = "sinr";
  std::size_t rows = 20;
  double period_s = 1.0;            // [s] between refreshes
  bool once = false;                // print once after wait_s, plain, and exit
  double wait_s = 2.0;              // [s] with --once
  double disconnected_rho_d = 0.5;  // FleetViewConfig::disconnected_rho_d
  double kpi_budget_per_s = 500.0;  // FleetSubscriberConfig::kpi_budget_per_s
};

struct ServeArgs {
  std::string http = "127.0.0.1:8080";  // address:port the page is served on
  int threads = 16;                     // viewers served at once
  std::string config;                   // scenario YAML for the coverage map; "" = the paper's
  std::optional<double> altitude_m;     // [m] of the coverage map (default: uav.altitude_m)
  double map_step_m = 25.0;             // [m] grid step of the coverage map
  double kpi_budget_per_s = 500.0;      // FleetSubscriberConfig::kpi_budget_per_s
};

// --kpi-budget: [0, 1e6] KPIs/s.
void check_kpi_budget(double kpi_budget_per_s, FieldErrors& errors);

int run_list(const MonitorArgs& common, const ListArgs& args, StopFlag& stop);
int run_echo(const MonitorArgs& common, const EchoArgs& args, StopFlag& stop);
int run_hz(const MonitorArgs& common, const HzArgs& args, StopFlag& stop);
int run_top(const MonitorArgs& common, const TopArgs& args, StopFlag& stop);
int run_serve(const MonitorArgs& common, const ServeArgs& args, StopFlag& stop);

}  // namespace skylink::monitor
