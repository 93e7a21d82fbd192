// The stress run's report: the agent processes' results and loop records merged, the
// service's CPU and memory (summed over its shards), and the verdict. Written as stress.json, a
// one-screen text summary, timeline.csv (per second) and, with --plot, stress.png.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "skylink/stress/loop_log.hpp"
#include "skylink/stress/metrics_scrape.hpp"
#include "skylink/stress/process_usage.hpp"
#include "skylink/stress/stress_options.hpp"
#include "skylink/stress/worker_result.hpp"

namespace skylink::stress {

struct Percentiles {
  std::uint64_t count = 0;
  double p50 = 0.0, p90 = 0.0, p99 = 0.0, max = 0.0;
};
Percentiles percentiles(std::vector<float> values);  // nearest rank; zeros when empty

struct TimelineRow {
  double t_s = 0.0;  // start of the second
  std::uint64_t segments = 0;
  double loop_p50_ms = 0.0, loop_p99_ms = 0.0;
};

// One skylink-netsvc of the run: the ids it served, how it ended, its usage when ready
// (idle) and when the agents had ended, and its log.
struct ShardRun {
  UavRange ids;
  int pid = 0;
  int exit_code = 0;
  ProcessUsage idle, end;
  std::string log;
  int metrics_port = 0;                 // its service.metrics_listen on loopback; 0 = none
  std::optional<MetricSeries> metrics;  // scraped when the agents ended
};

// The service's own figures, from /metrics (summed over the shards).
struct ServiceFigures {
  std::string source;  // "metrics", or "log" for a service without /metrics (drops only)
  std::uint64_t registrations_accepted = 0;
  std::uint64_t missions_done = 0;
  std::uint64_t missions_expired = 0;
  std::uint64_t kpis_published = 0;
  std::uint64_t commands_received = 0;
  std::uint64_t commands_accepted = 0;
};

struct StressReport {
  StressOptions options;
  std::uint32_t domain = 0;
  WorkerResult healthy;  // summed over the healthy processes
  WorkerResult faulty;
  std::uint64_t kpis_lost = 0;            // healthy UAVs that heard nothing for their timeout
  double wall_s = 0.0;                    // first to last loop of the run
  double segments_per_s = 0.0;            // healthy segments / wall_s
  double sustained_segments_per_s = 0.0;  // median of the full seconds in between
  Percentiles loop_ms;
  Percentiles late_ms;  // realtime only: loop minus the segment's scheduled duration
  std::vector<ShardRun> shards;
  ProcessUsage service_idle, service_end;  // summed over the shards
  double service_cpu_s = 0.0;              // during the run, all shards
  double service_kib_per_uav = 0.0;        // (peak RSS - idle RSS) / UAVs, summed over shards
  double agents_cpu_s = 0.0;
  double agents_peak_rss_kib = 0.0;  // the largest agent process
  double service_cpu_us_per_segment = 0.0, agents_cpu_us_per_segment = 0.0;
  std::map<std::string, std::uint64_t> service_dropped;  // from /metrics (or the log), summed
  ServiceFigures service_figures;
  std::vector<TimelineRow> timeline;
  std::vector<std::string> problems;  // empty = pass
};

StressReport build_report(const StressOptions& options, const std::vector<WorkerResult>& workers,
                          std::vector<LoopRecord> loops, const std::vector<ShardRun>& shards);
// One service serving every UAV (exit code 0).
StressReport build_report(const StressOptions& options, const std::vector<WorkerResult>& workers,
                          std::vector<LoopRecord> loops, const ProcessUsage& service_idle,
                          const ProcessUsage& service_end, const std::string& service_log);

// "dropped unknown=0 done=3 ..." of the last "summary:" line of the service's log: the drops
// of a service that has no /metrics (an older build in an A/B run).
std::map<std::string, std::uint64_t> last_dropped_counts(const std::string& service_log);

std::string format_report(const StressReport& report);
// stress.json, summary.txt, timeline.csv and, with plot, stress.png. False when the plot was
// asked for and not drawn (gnuplot missing or failing, logged); the other files are written.
bool write_report_files(const StressReport& report, const std::string& out, bool plot);

}  // namespace skylink::stress
