// skylink-monitor top: the fleet as a terminal table, refreshed in place on a terminal
// (plain, one table after another, when the output is not one), or once with --once.
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <iostream>

#include "monitor_session.hpp"
#include "skylink/monitor/commands.hpp"
#include "skylink/monitor/top_table.hpp"

namespace skylink::monitor {

namespace {

FieldErrors check(const TopArgs& args) {
  FieldErrors errors;
  if (!parse_top_sort(args.sort)) errors.push_back({"--sort", args.sort, kTopSortChoices});
  if (args.rows == 0 || args.rows > 100000) {
    errors.push_back({"--rows", std::to_string(args.rows), "1..100000"});
  }
  if (!(std::isfinite(args.period_s) && args.period_s >= 0.1 && args.period_s <= 3600.0)) {
    errors.push_back({"--period-s", fmt::format("{}", args.period_s), "[0.1, 3600] s"});
  }
  if (!(std::isfinite(args.wait_s) && args.wait_s >= 0.0 && args.wait_s <= 3600.0)) {
    errors.push_back({"--wait-s", fmt::format("{}", args.wait_s), "[0, 3600] s"});
  }
  if (!(args.disconnected_rho_d >= 0.0 && args.disconnected_rho_d <= 1.0)) {
    errors.push_back(
        {"--disconnected-rho-d", fmt::format("{}", args.disconnected_rho_d), "[0, 1]"});
  }
  check_kpi_budget(args.kpi_budget_per_s, errors);
  return errors;
}

}  // namespace

int run_top(const MonitorArgs& common, const TopArgs& args, StopFlag& stop) {
  return guarded([&] {
    FleetViewConfig config;
    config.disconnected_rho_d = args.disconnected_rho_d;
    config.history_segments = 0;  // the table shows the latest segment only
    FleetSubscriberConfig sampling;
    sampling.kpi_budget_per_s = args.kpi_budget_per_s;
    MonitorSession session(common, check(args), config, true, sampling);
    const TopSort sort = *parse_top_sort(args.sort);
    using Clock = std::chrono::steady_clock;
    const double period_s = args.once ? args.wait_s : args.period_s;
    const auto period =
        std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period_s));
    const bool terminal = !args.once && isatty(STDOUT_FILENO) == 1;
    FleetSubscriber& subscriber = session.subscriber();
    Clock::time_point next = Clock::now();
    for (;;) {
      next += period;
      if (stop.wait_for(next - Clock::now())) return kExitSignalBase + stop.signal();
      subscriber.adapt_sample();
      const std::string table = render_top(
          session.view().uavs(), session.view().state_counts(),
          {subscriber.estimated_kpis_per_s(), subscriber.sample_modulus()}, sort, args.rows);
      // Home and clear, then the table: refreshed in place.
      if (terminal) std::cout << "\x1b[H\x1b[2J";
      std::cout << table << (terminal ? "" : "\n") << std::flush;
      if (args.once) return kExitOk;
    }
  });
}

}  // namespace skylink::monitor
