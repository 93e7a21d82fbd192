// skylink-stress: a load generator that looks like a real fleet. It starts skylink-netsvc (or
// --shards of them, each serving a contiguous share of the uav_ids) and --procs agent
// processes on this host (a pid-derived DDS domain, the default transports or --udp-only),
// flies --uavs UAVs to the end of their --max-segments missions or for --duration-s, and
// reports registrations, KPIs lost / duplicated / out of order, loop latency, throughput, and
// the CPU and memory of the service and the agents (docs/performance.md).
//   skylink-stress --uavs 1000 --procs 4
//   skylink-stress --uavs 1000 --procs 4 --clock realtime --time-scale 0.2 --plot
//   skylink-stress --uavs 2000 --procs 4 --shards 2 --udp-only
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <atomic>

#include "skylink/client/stop_signals.hpp"
#include "skylink/client/version.hpp"
#include "skylink/common/field_error.hpp"
#include "skylink/stress/coordinator.hpp"
#include "skylink/stress/workers.hpp"

namespace {

std::atomic<int> g_signal{0};

void add_options(CLI::App& app, skylink::stress::StressOptions& o, std::int64_t& t0_ns) {
  app.add_option("--uavs", o.uavs, "UAVs in all")->capture_default_str();
  app.add_option("--procs", o.procs, "Agent processes for the healthy UAVs")->capture_default_str();
  app.add_option("--faulty-pct", o.faulty_pct,
                 "Share of UAVs, %, in a faulty agent process: they die, stall or lie in turn")
      ->capture_default_str();
  app.add_option("--clock", o.clock, "The service's clock: lockstep or realtime")
      ->capture_default_str();
  app.add_option("--time-scale", o.time_scale, "realtime: wall seconds per simulated second")
      ->capture_default_str();
  app.add_option("--ramp-s", o.ramp_s, "Registrations spread over this long, s")
      ->capture_default_str();
  app.add_option("--duration-s", o.duration_s, "The run stops after this long, s")
      ->capture_default_str();
  app.add_option("--max-segments", o.max_segments, "Segments per mission (50 m each)")
      ->capture_default_str();
  app.add_option("--command-deadline", o.command_deadline_s,
                 "The service's command deadline, s: dying agents' UAVs expire after it")
      ->capture_default_str();
  app.add_option("--out", o.out, "Output folder")->capture_default_str();
  app.add_option("--delivery", o.delivery,
                 "How the healthy agent processes talk to the service: per-uav (a KPI and a "
                 "command sample per UAV and segment) or batch (one sample per process and round)")
      ->capture_default_str();
  app.add_flag("--plot", o.plot, "Throughput and latency over time as stress.png (gnuplot)");
  app.add_option("--config", o.config, "Scenario YAML (default: the paper's scenario)");
  app.add_option("--service", o.service_bin,
                 "skylink-netsvc to start (default: next to this program or in the build tree)");
  app.add_option("--qos-file", o.qos_file,
                 "Fast DDS QoS profiles XML for the service and the agents (default: compiled in)");
  app.add_option("--service-workers", o.service_workers,
                 "The service's segment workers (default: its own, one per core)");
  app.add_option("--domain", o.domain, "DDS domain (default: derived from the process id)");
  app.add_option("--first-uav-id", o.first_uav_id, "The smallest uav_id")->capture_default_str();
  app.add_option("--shards", o.shards,
                 "skylink-netsvc processes, each serving an even, contiguous share of the "
                 "uav_ids (--shard); shard i gets SKYLINK_STRESS_SHARD=i in its environment")
      ->capture_default_str();
  app.add_flag("--udp-only", o.udp_only,
               "UDPv4 only, no shared memory, for the service(s) and the agents (default: both)");
  app.add_option("--security-dir", o.security_dir,
                 "DDS Security on, with this scripts/make-pki.sh folder: identity netsvc for "
                 "the service(s), stress for the agent processes (default: off)");
  app.add_option("--worker", o.worker_index, "(internal) run agent process N")->group("");
  app.add_option("--t0-ns", t0_ns, "(internal) the run's start, steady clock")->group("");
}

}  // namespace

int main(int argc, char** argv) {
  skylink::client::take_stop_signals([](int sig) { g_signal = sig; });

  auto logger = spdlog::stderr_color_mt("stress");
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("[%H:%M:%S.%e] [%n] [%^%l%$] %v");

  CLI::App app{"skylink-stress: load skylink-netsvc with a fleet of UAV agents and measure it"};
  app.set_version_flag("--version", std::string("skylink-stress ") + skylink::client::kVersion);
  skylink::stress::StressOptions options;
  std::int64_t t0_ns = 0;
  add_options(app, options, t0_ns);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : skylink::stress::kExitBadInput;
  }
  const skylink::FieldErrors errors = skylink::stress::validate_stress_options(options);
  if (!errors.empty()) {
    spdlog::error("{} bad option(s):", errors.size());
    for (const auto& e : errors) spdlog::error("  {}", e.to_string());
    return skylink::stress::kExitBadInput;
  }
  try {
    if (options.worker_index < 0) {
      return skylink::stress::run_coordinator(options, argv[0], g_signal);
    }
    spdlog::set_pattern(fmt::format("[%H:%M:%S.%e] [agents-{}] [%^%l%$] %v", options.worker_index));
    spdlog::set_level(spdlog::level::warn);
    const std::chrono::steady_clock::time_point run_start{std::chrono::nanoseconds(t0_ns)};
    return options.worker_index < static_cast<int>(options.procs)
               ? skylink::stress::run_healthy_worker(options, run_start, g_signal)
               : skylink::stress::run_faulty_worker(options, run_start, g_signal);
  } catch (const skylink::InputError& e) {
    for (const auto& error : e.errors()) spdlog::error("  {}", error.to_string());
    return skylink::stress::kExitBadInput;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return skylink::stress::kExitCannotRun;
  }
}
