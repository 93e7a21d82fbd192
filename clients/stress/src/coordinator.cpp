#include "skylink/stress/coordinator.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <thread>

#include "skylink/dds/domain_id.hpp"
#include "skylink/mission/mission_world.hpp"
#include "skylink/stress/child_process.hpp"
#include "skylink/stress/stress_report.hpp"
#include "skylink/stress/workers.hpp"

namespace skylink::stress {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr auto kServiceReadyLimit = std::chrono::seconds(120);
constexpr auto kStopGrace = std::chrono::seconds(20);
constexpr auto kMetricsScrapeTimeout = std::chrono::milliseconds(5000);

std::string number(double v) {
  return fmt::format("{}", v);
}

// Shard `ids` of `shards`: K = 1 serves every uav_id (no --shard), as a single service does.
// True if the service binary has --metrics (service.metrics_listen); an older build, as an
// A/B run may give with --service, has not.
bool has_metrics_option(const std::string& binary) {
  const std::string command = "'" + binary + "' --help 2>/dev/null";
  FILE* help = popen(command.c_str(), "r");
  if (help == nullptr) return false;
  std::string text;
  char buffer[4096];
  while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, help)) text.append(buffer, n);
  pclose(help);
  return text.find("--metrics") != std::string::npos;
}

std::vector<std::string> service_argv(const StressOptions& o, const std::string& binary,
                                      const UavRange& ids, int metrics_port) {
  std::vector<std::string> a = {binary,
                                "--domain",
                                std::to_string(o.domain),
                                "--clock",
                                o.clock,
                                "--time-scale",
                                number(o.time_scale),
                                "--command-deadline",
                                number(o.command_deadline_s),
                                "--max-uavs",
                                std::to_string(ids.size()),
                                "--summary-period",
                                "1"};
  if (o.shards > 1) a.insert(a.end(), {"--shard", fmt::format("{}-{}", ids.first, ids.last)});
  if (metrics_port > 0) a.insert(a.end(), {"--metrics", fmt::format("127.0.0.1:{}", metrics_port)});
  if (o.udp_only) a.emplace_back("--udp-only");
  if (!o.config.empty()) a.insert(a.end(), {"--config", o.config});
  if (!o.qos_file.empty()) a.insert(a.end(), {"--qos-file", o.qos_file});
  if (o.service_workers > 0) a.insert(a.end(), {"--workers", std::to_string(o.service_workers)});
  if (!o.security_dir.empty()) a.insert(a.end(), {"--security-dir", o.security_dir});
  return a;
}

std::vector<std::string> worker_argv(const StressOptions& o, const std::string& self, int index,
                                     Clock::time_point run_start) {
  std::vector<std::string> a = {self,
                                "--worker",
                                std::to_string(index),
                                "--t0-ns",
                                std::to_string(run_start.time_since_epoch().count()),
                                "--uavs",
                                std::to_string(o.uavs),
                                "--procs",
                                std::to_string(o.procs),
                                "--faulty-pct",
                                number(o.faulty_pct),
                                "--clock",
                                o.clock,
                                "--time-scale",
                                number(o.time_scale),
                                "--ramp-s",
                                number(o.ramp_s),
                                "--max-segments",
                                std::to_string(o.max_segments),
                                "--command-deadline",
                                number(o.command_deadline_s),
                                "--domain",
                                std::to_string(o.domain),
                                "--first-uav-id",
                                std::to_string(o.first_uav_id),
                                "--delivery",
                                o.delivery,
                                "--out",
                                o.out};
  if (!o.config.empty()) a.insert(a.end(), {"--config", o.config});
  if (!o.qos_file.empty()) a.insert(a.end(), {"--qos-file", o.qos_file});
  if (o.udp_only) a.emplace_back("--udp-only");
  if (!o.security_dir.empty()) a.insert(a.end(), {"--security-dir", o.security_dir});
  return a;
}

// "skylink-netsvc", or with several shards "skylink-netsvc shard <i> (uav_ids a-b)".
std::string service_name(const StressOptions& o, std::uint32_t index) {
  if (o.shards == 1) return "skylink-netsvc";
  const UavRange ids = shard_range(o, index);
  return fmt::format("skylink-netsvc shard {} (uav_ids {}-{})", index, ids.first, ids.last);
}

// Builds (or loads from the disk cache) the radio map of the missions' altitude, so that the
// service's first segments do not pay for it inside the measurement.
void warm_radio_map(const StressOptions& o) {
  const Scenario scenario = stress_scenario(o);
  if (!scenario.radio_map.enabled) return;
  const auto t0 = Clock::now();
  MissionWorld(scenario).radio_map(scenario.uav.altitude_m);
  spdlog::info("radio map at {} m ready in {:.1f} s (cache: radio_map.cache_dir)",
               scenario.uav.altitude_m, std::chrono::duration<double>(Clock::now() - t0).count());
}

}  // namespace

std::string find_service_binary(const StressOptions& o, const std::string& self_path) {
  if (!o.service_bin.empty()) {
    if (::access(o.service_bin.c_str(), X_OK) != 0) {
      throw std::runtime_error("--service " + o.service_bin + ": not an executable file");
    }
    return o.service_bin;
  }
  const fs::path self = fs::absolute(self_path).parent_path();
  for (const fs::path& p :
       {self / "skylink-netsvc", self / ".." / ".." / "services" / "netsvc" / "skylink-netsvc"}) {
    if (::access(p.c_str(), X_OK) == 0) return fs::weakly_canonical(p).string();
  }
  throw std::runtime_error("skylink-netsvc not found next to " + self.string() +
                           " nor in the build tree; give it with --service");
}

int run_coordinator(StressOptions o, const std::string& self_path,
                    const std::atomic<int>& stop_signal) {
  if (o.domain == 0) o.domain = dds::domain_id_for_this_process();
  fs::create_directories(o.out);
  for (const auto& entry : fs::directory_iterator(o.out)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("worker-", 0) == 0 || name.rfind("loops-", 0) == 0 ||
        name.rfind("netsvc-", 0) == 0) {
      fs::remove(entry.path());  // a former run's (netsvc-<i>.log: of one with more shards)
    }
  }
  const std::string service_bin = find_service_binary(o, self_path);
  warm_radio_map(o);

  // The shards: each one's ids, log and process; all started, then each waited for.
  std::vector<ShardRun> shards(o.shards);
  std::vector<std::unique_ptr<ChildProcess>> services;
  const bool metrics = has_metrics_option(service_bin);
  if (!metrics) spdlog::warn("{} has no --metrics: its drops are read from its log", service_bin);
  for (std::uint32_t i = 0; i < o.shards; ++i) {
    ShardRun& shard = shards[i];
    shard.ids = shard_range(o, i);
    shard.log = o.shards == 1 ? o.out + "/netsvc.log" : fmt::format("{}/netsvc-{}.log", o.out, i);
    shard.metrics_port = metrics ? free_loopback_port() : 0;
    services.push_back(std::make_unique<ChildProcess>(
        service_argv(o, service_bin, shard.ids, shard.metrics_port), shard.log,
        std::vector<std::string>{fmt::format("SKYLINK_STRESS_SHARD={}", i)}));
    shard.pid = services.back()->pid();
  }
  for (std::uint32_t i = 0; i < o.shards; ++i) {
    if (!wait_for_text(shards[i].log, "ready: domain=", *services[i], kServiceReadyLimit)) {
      spdlog::error("{} did not get ready (see {})", service_name(o, i), shards[i].log);
      return kExitCannotRun;
    }
  }
  for (std::uint32_t i = 0; i < o.shards; ++i) {
    ShardRun& shard = shards[i];
    shard.idle = process_usage(shard.pid).value_or(ProcessUsage{});
    if (o.shards == 1) {
      spdlog::info("service pid {} ready on domain {}, idle RSS {:.1f} MiB", shard.pid, o.domain,
                   shard.idle.rss_kib / 1024.0);
    } else {
      spdlog::info(
          "service shard {} (uav_ids {}-{}) pid {} ready on domain {}, idle RSS {:.1f} MiB", i,
          shard.ids.first, shard.ids.last, shard.pid, o.domain, shard.idle.rss_kib / 1024.0);
    }
  }

  const auto run_start = Clock::now();
  const FleetSplit split = split_fleet(o);
  std::vector<std::unique_ptr<ChildProcess>> workers;
  const int processes = static_cast<int>(o.procs) + (split.faulty > 0 ? 1 : 0);
  for (int i = 0; i < processes; ++i) {
    workers.push_back(std::make_unique<ChildProcess>(worker_argv(o, self_path, i, run_start),
                                                     fmt::format("{}/agents-{}.log", o.out, i)));
  }
  spdlog::info("{} agent processes started: {} healthy UAVs, {} faulty; ramp {} s, at most {} s",
               processes, split.healthy, split.faulty, o.ramp_s, o.duration_s);

  const auto deadline = run_start + std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>(o.duration_s));
  bool stopped = false;
  while (true) {
    const bool all_ended =
        std::all_of(workers.begin(), workers.end(), [](auto& w) { return w->poll().has_value(); });
    if (all_ended) break;
    if (!stopped && (Clock::now() >= deadline || stop_signal != 0)) {
      spdlog::warn("{}: stopping the agents", stop_signal != 0 ? "signal" : "--duration-s reached");
      for (auto& w : workers) w->signal(SIGTERM);
      stopped = true;
    }
    if (stopped && Clock::now() >= deadline + kStopGrace) {
      for (auto& w : workers) w->signal(SIGKILL);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  for (std::uint32_t i = 0; i < o.shards; ++i) {
    shards[i].end = process_usage(shards[i].pid).value_or(ProcessUsage{});
    if (shards[i].metrics_port == 0) continue;
    // The service's own count of what happened, before it stops.
    const std::optional<std::string> text =
        http_get_loopback(shards[i].metrics_port, "/metrics", kMetricsScrapeTimeout);
    if (text) {
      shards[i].metrics = parse_prometheus_text(*text);
    } else {
      spdlog::error("{}: no answer on http://127.0.0.1:{}/metrics", service_name(o, i),
                    shards[i].metrics_port);
    }
  }
  // SIGTERM to every shard at once, then each gets the grace (from then) before SIGKILL.
  for (auto& service : services) service->signal(SIGTERM);
  const auto stop_deadline = Clock::now() + kStopGrace;
  for (std::uint32_t i = 0; i < o.shards; ++i) {
    const auto left = std::max(Clock::duration::zero(), stop_deadline - Clock::now());
    std::optional<int> code =
        services[i]->wait_for(std::chrono::duration_cast<std::chrono::milliseconds>(left));
    shards[i].exit_code = code ? *code : services[i]->stop(std::chrono::milliseconds(0));
    if (shards[i].exit_code != 0) {
      spdlog::warn("{} exited with {}", service_name(o, i), shards[i].exit_code);
    }
  }

  std::vector<WorkerResult> results;
  std::vector<LoopRecord> loops;
  bool missing = false;
  for (int i = 0; i < processes; ++i) {
    try {
      results.push_back(read_worker_result(fmt::format("{}/worker-{}.json", o.out, i)));
    } catch (const std::exception& e) {
      spdlog::error("{} (exit {}; see {}/agents-{}.log)", e.what(), workers[i]->poll().value_or(-1),
                    o.out, i);
      missing = true;
    }
    const auto part = read_loop_records(fmt::format("{}/loops-{}.bin", o.out, i));
    loops.insert(loops.end(), part.begin(), part.end());
  }
  StressReport report = build_report(o, results, std::move(loops), shards);
  report.domain = o.domain;
  if (missing) report.problems.push_back("an agent process wrote no result");
  for (std::uint32_t i = 0; i < o.shards; ++i) {
    if (shards[i].metrics_port > 0 && !shards[i].metrics) {
      report.problems.push_back(fmt::format("{}: its /metrics did not answer", service_name(o, i)));
    }
  }
  for (std::uint32_t i = 0; i < o.shards; ++i) {
    if (shards[i].exit_code != 0) {
      report.problems.push_back(
          fmt::format("{} exited with {}", service_name(o, i), shards[i].exit_code));
    }
  }
  const bool plotted = write_report_files(report, o.out, o.plot) && o.plot;
  std::fputs(format_report(report).c_str(), stdout);
  std::printf("  outputs        %s/{stress.json,summary.txt,timeline.csv%s}\n", o.out.c_str(),
              plotted ? ",stress.png" : "");
  if (o.plot && !plotted) {
    // Not part of the verdict, which is about the service: the exit code stays the verdict's.
    spdlog::error("--plot: stress.png was not drawn (see above); the other outputs are written");
  }
  return report.problems.empty() ? kExitPass : kExitProblems;
}

}  // namespace skylink::stress
