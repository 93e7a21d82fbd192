#include "dds_ceiling_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

namespace skylink::ceiling {

namespace {

std::uint64_t count(const nlohmann::json& j, const char* key) {
  return j.value(key, std::uint64_t{0});
}

}  // namespace

CeilingReport build_report(const CeilingOptions& o, const nlohmann::json& service,
                           const std::vector<nlohmann::json>& agents) {
  CeilingReport r;
  r.options = o;
  r.kpis_expected = std::uint64_t{o.uavs} * o.segments;
  r.commands = count(service, "commands");
  LatencyHistogram loops;
  std::int64_t first_ns = std::numeric_limits<std::int64_t>::max();
  std::int64_t last_ns = std::numeric_limits<std::int64_t>::min();
  std::uint64_t duplicates = 0, out_of_order = 0, wrong_done = 0, unfinished = 0, foreign = 0,
                write_failures = 0, untaken = 0;
  double agents_process_cpu_s = 0.0;
  std::vector<std::string> named;
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const nlohmann::json& a = agents[i];
    r.kpis += count(a, "kpis");
    duplicates += count(a, "duplicates");
    out_of_order += count(a, "out_of_order");
    wrong_done += count(a, "wrong_done");
    unfinished += count(a, "unfinished");
    foreign += count(a, "foreign");
    untaken += count(a, "untaken");
    write_failures += count(a, "write_failures");
    r.agents_cpu_s += a.value("cpu_steady_s", 0.0);
    agents_process_cpu_s += a.value("cpu_process_s", 0.0);
    first_ns = std::min(first_ns, a.value("first_command_ns", first_ns));
    // 0: the agent finished no UAV, which only problems explain.
    const std::int64_t last = a.value("last_kpi_ns", std::int64_t{0});
    if (last != 0) last_ns = std::max(last_ns, last);
    loops.merge(a.value("loops", nlohmann::json::array()));
    for (const auto& text : a.value("named", std::vector<std::string>{})) {
      named.push_back(fmt::format("agents-{}: {}", i, text));
    }
  }
  if (last_ns > first_ns) r.wall_s = static_cast<double>(last_ns - first_ns) * 1e-9;
  if (r.wall_s > 0.0) r.segments_per_s = static_cast<double>(r.kpis) / r.wall_s;
  r.loop = loops.summary();
  r.service_cpu_s = service.value("cpu_steady_s", 0.0);
  if (r.kpis > 0) {
    const double per_segment_us = 1e6 / static_cast<double>(r.kpis);
    r.service_cpu_us_per_segment = r.service_cpu_s * per_segment_us;
    r.agent_cpu_us_per_segment = r.agents_cpu_s * per_segment_us;
    r.service_process_cpu_us_per_segment = service.value("cpu_process_s", 0.0) * per_segment_us;
    r.agent_process_cpu_us_per_segment = agents_process_cpu_s * per_segment_us;
  }

  const auto problem = [&r](std::uint64_t n, const std::string& text) {
    if (n > 0) r.problems.push_back(fmt::format("{} {}", n, text));
  };
  problem(r.kpis_expected - std::min(r.kpis, r.kpis_expected),
          fmt::format("KPIs lost ({} of {} taken; {} UAVs unfinished)", r.kpis, r.kpis_expected,
                      unfinished));
  problem(untaken,
          "of them in an agent's reader at the end, never taken (no on_data_available came)");
  problem(duplicates, "KPIs taken twice");
  problem(out_of_order, "KPIs out of order");
  problem(wrong_done, "KPIs with a wrong done flag");
  problem(foreign, "KPIs of another process's UAVs (the uav_id filter let them through)");
  problem(write_failures, "speed_command writes failed");
  problem(count(service, "write_failures"), "link_kpi writes failed");
  // Rejected commands are sent again by the reliable writer (skylink-netsvc logs them too, as
  // warnings): counted, not failures. What was lost for good shows as a KPI missing above.
  r.commands_rejected = count(service, "commands_rejected");
  r.commands_rejected_last_reason = service.value("commands_rejected_last_reason", 0);
  r.commands_lost = count(service, "commands_lost");
  r.problems.insert(r.problems.end(), named.begin(), named.end());
  return r;
}

std::string format_report_line(const CeilingReport& r) {
  const CeilingOptions& o = r.options;
  return fmt::format(
      "dds_ceiling: uavs={} procs={} segments={} mode={} transport={} kpis={}/{} wall_s={:.3f} "
      "segments_per_s={:.0f} loop_p50_ms={:.3f} loop_p99_ms={:.3f} loop_max_ms={:.3f} "
      "service_cpu_us_per_segment={:.1f} agent_cpu_us_per_segment={:.1f} commands_rejected={} "
      "verdict={}",
      o.uavs, o.procs, o.segments, mode_name(o), o.udp_only ? "udp" : "shm+udp", r.kpis,
      r.kpis_expected, r.wall_s, r.segments_per_s, r.loop.p50_ms, r.loop.p99_ms, r.loop.max_ms,
      r.service_cpu_us_per_segment, r.agent_cpu_us_per_segment, r.commands_rejected,
      r.problems.empty() ? "PASS" : "FAIL");
}

nlohmann::json report_json(const CeilingReport& r) {
  const CeilingOptions& o = r.options;
  return {{"uavs", o.uavs},
          {"procs", o.procs},
          {"segments", o.segments},
          {"udp_only", o.udp_only},
          {"mode", mode_name(o)},
          {"domain", o.domain},
          {"kpis_expected", r.kpis_expected},
          {"kpis_taken", r.kpis},
          {"commands_taken", r.commands},
          {"commands_rejected", r.commands_rejected},
          {"commands_rejected_last_reason", r.commands_rejected_last_reason},
          {"commands_lost", r.commands_lost},
          {"wall_s", r.wall_s},
          {"segments_per_s", r.segments_per_s},
          {"loop_p50_ms", r.loop.p50_ms},
          {"loop_p90_ms", r.loop.p90_ms},
          {"loop_p99_ms", r.loop.p99_ms},
          {"loop_max_ms", r.loop.max_ms},
          {"service_cpu_s", r.service_cpu_s},
          {"agents_cpu_s", r.agents_cpu_s},
          {"service_cpu_us_per_segment", r.service_cpu_us_per_segment},
          {"agent_cpu_us_per_segment", r.agent_cpu_us_per_segment},
          {"service_process_cpu_us_per_segment", r.service_process_cpu_us_per_segment},
          {"agent_process_cpu_us_per_segment", r.agent_process_cpu_us_per_segment},
          {"problems", r.problems}};
}

}  // namespace skylink::ceiling
