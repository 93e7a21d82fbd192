// skylink-monitor hz: how many KPIs and commands the fleet exchanges per second, counted
// per UAV (a batch entry counts as one), and the batch samples per second.
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <iostream>

#include "monitor_session.hpp"
#include "skylink/monitor/commands.hpp"
#include "skylink/monitor/rate_meter.hpp"

namespace skylink::monitor {

namespace {

FieldErrors check(const HzArgs& args) {
  FieldErrors errors;
  if (!(std::isfinite(args.period_s) && args.period_s >= 0.1 && args.period_s <= 3600.0)) {
    errors.push_back({"--period-s", fmt::format("{}", args.period_s), "[0.1, 3600] s"});
  }
  if (!(std::isfinite(args.window_s) && args.window_s >= args.period_s &&
        args.window_s <= 3600.0)) {
    errors.push_back({"--window-s", fmt::format("{}", args.window_s), "[--period-s, 3600] s"});
  }
  if (args.count && *args.count == 0) errors.push_back({"--count", "0", ">= 1"});
  return errors;
}

}  // namespace

int run_hz(const MonitorArgs& common, const HzArgs& args, StopFlag& stop) {
  return guarded([&] {
    // Exact rates: every KPI and command (each agent sends its commands to the monitor too).
    FleetSubscriberConfig every_sample;
    every_sample.commands = true;
    every_sample.kpi_budget_per_s = 0.0;
    MonitorSession session(common, check(args), FleetViewConfig{}, true, every_sample);
    using Clock = RateMeter::Clock;
    const auto window =
        std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(args.window_s));
    const auto period =
        std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(args.period_s));
    RateMeter kpis(window), commands(window), kpi_batches(window), command_batches(window);
    const auto read = [&] {
      const Clock::time_point now = Clock::now();
      const FleetCounters c = session.view().counters();
      kpis.add(now, c.kpis);
      commands.add(now, c.commands);
      kpi_batches.add(now, c.kpi_batches);
      command_batches.add(now, c.command_batches);
    };
    read();
    Clock::time_point next = Clock::now() + period;
    for (std::uint32_t reports = 0; !args.count || reports < *args.count; ++reports) {
      if (stop.wait_for(next - Clock::now())) return kExitSignalBase + stop.signal();
      next += period;
      read();
      std::cout << fmt::format(
                       "link_kpi {:.1f}/s  speed_command {:.1f}/s  link_kpi_batch {:.1f}/s  "
                       "speed_command_batch {:.1f}/s  (per UAV; window {:.1f} s)",
                       kpis.per_second(), commands.per_second(), kpi_batches.per_second(),
                       command_batches.per_second(), kpis.span_s())
                << std::endl;
    }
    return kExitOk;
  });
}

}  // namespace skylink::monitor
