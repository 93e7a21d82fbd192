#include "skylink/stress/stress_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "skylink/client/gnuplot.hpp"

namespace skylink::stress {
namespace {

void add(WorkerResult& sum, const WorkerResult& w) {
  sum.uavs += w.uavs;
  sum.accepted += w.accepted;
  sum.rejected += w.rejected;
  sum.unanswered += w.unanswered;
  sum.done += w.done;
  sum.expired += w.expired;
  sum.timed_out += w.timed_out;
  sum.out_of_order += w.out_of_order;
  sum.other_failures += w.other_failures;
  sum.interrupted += w.interrupted;
  sum.segments += w.segments;
  sum.duplicates += w.duplicates;
  sum.foreign += w.foreign;
  sum.commands += w.commands;
  sum.bad_commands += w.bad_commands;
  sum.dying += w.dying;
  sum.stalling += w.stalling;
  sum.lying += w.lying;
  sum.cpu_s += w.cpu_s;
  sum.peak_rss_kib = std::max(sum.peak_rss_kib, w.peak_rss_kib);
}

double nearest_rank(const std::vector<float>& sorted, double q) {
  const auto n = static_cast<double>(sorted.size());
  const auto rank = static_cast<std::size_t>(std::max(1.0, std::ceil(q * n)));
  return sorted[std::min(rank, sorted.size()) - 1];
}

nlohmann::json to_json(const Percentiles& p) {
  return {{"count", p.count}, {"p50", p.p50}, {"p90", p.p90}, {"p99", p.p99}, {"max", p.max}};
}

nlohmann::json to_json(const ProcessUsage& u) {
  return {{"cpu_s", u.cpu_s}, {"rss_kib", u.rss_kib}, {"peak_rss_kib", u.peak_rss_kib}};
}

void add(ProcessUsage& sum, const ProcessUsage& u) {
  sum.cpu_s += u.cpu_s;
  sum.rss_kib += u.rss_kib;
  sum.peak_rss_kib += u.peak_rss_kib;
}

std::string range_text(const UavRange& r) {
  return fmt::format("{}-{}", r.first, r.last);
}

nlohmann::json to_json(const ShardRun& s) {
  return {{"range", range_text(s.ids)},
          {"first_uav_id", s.ids.first},
          {"last_uav_id", s.ids.last},
          {"pid", s.pid},
          {"exit_code", s.exit_code},
          {"cpu_s", s.end.cpu_s - s.idle.cpu_s},
          {"idle_rss_kib", s.idle.rss_kib},
          {"peak_rss_kib", s.end.peak_rss_kib},
          {"log", s.log}};
}

nlohmann::json to_json(const WorkerResult& w) {
  return {{"uavs", w.uavs},
          {"accepted", w.accepted},
          {"rejected", w.rejected},
          {"unanswered", w.unanswered},
          {"done", w.done},
          {"expired", w.expired},
          {"timed_out", w.timed_out},
          {"out_of_order", w.out_of_order},
          {"other_failures", w.other_failures},
          {"interrupted", w.interrupted},
          {"segments", w.segments},
          {"duplicates", w.duplicates},
          {"commands", w.commands},
          {"bad_commands", w.bad_commands},
          {"cpu_s", w.cpu_s},
          {"peak_rss_kib", w.peak_rss_kib}};
}

std::vector<TimelineRow> make_timeline(const std::vector<LoopRecord>& loops) {
  std::map<long, std::vector<float>> by_second;
  for (const LoopRecord& r : loops) by_second[static_cast<long>(r.t_s)].push_back(r.loop_us);
  std::vector<TimelineRow> rows;
  for (auto& [second, values] : by_second) {
    const Percentiles p = percentiles(std::move(values));
    rows.push_back({static_cast<double>(second), p.count, p.p50 / 1e3, p.p99 / 1e3});
  }
  return rows;
}

}  // namespace

Percentiles percentiles(std::vector<float> values) {
  Percentiles p;
  p.count = values.size();
  if (values.empty()) return p;
  std::sort(values.begin(), values.end());
  p.p50 = nearest_rank(values, 0.50);
  p.p90 = nearest_rank(values, 0.90);
  p.p99 = nearest_rank(values, 0.99);
  p.max = values.back();
  return p;
}

std::map<std::string, std::uint64_t> last_dropped_counts(const std::string& service_log) {
  std::ifstream in(service_log);
  std::string line, last;
  while (std::getline(in, line)) {
    if (line.find("summary:") != std::string::npos) last = line;
  }
  std::map<std::string, std::uint64_t> counts;
  const std::size_t at = last.find(" dropped ");
  if (at == std::string::npos) return counts;
  std::istringstream words(last.substr(at + 9));
  for (std::string word; words >> word;) {
    const std::size_t eq = word.find('=');
    if (eq == std::string::npos) continue;
    counts[word.substr(0, eq)] = std::stoull(word.substr(eq + 1));
  }
  return counts;
}

StressReport build_report(const StressOptions& o, const std::vector<WorkerResult>& workers,
                          std::vector<LoopRecord> loops, const ProcessUsage& service_idle,
                          const ProcessUsage& service_end, const std::string& service_log) {
  ShardRun service;
  service.ids = {o.first_uav_id, o.first_uav_id + o.uavs - 1};
  service.idle = service_idle;
  service.end = service_end;
  service.log = service_log;
  return build_report(o, workers, std::move(loops), std::vector<ShardRun>{service});
}

StressReport build_report(const StressOptions& o, const std::vector<WorkerResult>& workers,
                          std::vector<LoopRecord> loops, const std::vector<ShardRun>& shards) {
  StressReport r;
  r.options = o;
  r.domain = o.domain;
  r.faulty.kind = "faulty";
  for (const WorkerResult& w : workers) {
    add(w.kind == "faulty" ? r.faulty : r.healthy, w);
    r.agents_cpu_s += w.cpu_s;
    r.agents_peak_rss_kib = std::max(r.agents_peak_rss_kib, w.peak_rss_kib);
  }
  r.kpis_lost = r.healthy.timed_out;
  std::sort(loops.begin(), loops.end(),
            [](const LoopRecord& a, const LoopRecord& b) { return a.t_s < b.t_s; });
  if (loops.size() >= 2) r.wall_s = loops.back().t_s - loops.front().t_s;
  if (r.wall_s > 0.0) r.segments_per_s = static_cast<double>(loops.size()) / r.wall_s;
  r.timeline = make_timeline(loops);
  if (r.timeline.size() >= 3) {  // full seconds only: not the first and the last
    std::vector<float> rates;
    for (std::size_t i = 1; i + 1 < r.timeline.size(); ++i) {
      rates.push_back(static_cast<float>(r.timeline[i].segments));
    }
    r.sustained_segments_per_s = percentiles(rates).p50;
  }
  std::vector<float> loop_ms, late_ms;
  for (const LoopRecord& l : loops) {
    loop_ms.push_back(l.loop_us / 1e3F);
    late_ms.push_back(l.late_us / 1e3F);
  }
  r.loop_ms = percentiles(std::move(loop_ms));
  if (o.clock == "realtime") r.late_ms = percentiles(std::move(late_ms));
  r.shards = shards;
  r.service_figures.source = "metrics";
  for (const ShardRun& s : shards) {
    add(r.service_idle, s.idle);
    add(r.service_end, s.end);
    if (!s.metrics) {
      // A service without service.metrics_listen (an older build): its drops from its log.
      r.service_figures.source = "log";
      for (const auto& [reason, n] : last_dropped_counts(s.log)) r.service_dropped[reason] += n;
      continue;
    }
    const MetricSeries& m = *s.metrics;
    for (const auto& [reason, n] : dropped_counts(m)) r.service_dropped[reason] += n;
    const auto count = [&m](const std::string& key) {
      return static_cast<std::uint64_t>(std::llround(series_value(m, key)));
    };
    ServiceFigures& f = r.service_figures;
    f.registrations_accepted += count("skylink_registrations_total{outcome=\"accepted\"}");
    f.missions_done += count("skylink_missions_total{outcome=\"done\"}");
    f.missions_expired += count("skylink_missions_total{outcome=\"expired\"}");
    f.kpis_published += count("skylink_kpis_published_total");
    f.commands_received += count("skylink_commands_total{outcome=\"received\"}");
    f.commands_accepted += count("skylink_commands_total{outcome=\"accepted\"}");
  }
  r.service_cpu_s = r.service_end.cpu_s - r.service_idle.cpu_s;
  r.service_kib_per_uav =
      (r.service_end.peak_rss_kib - r.service_idle.rss_kib) / static_cast<double>(o.uavs);
  const double segments = static_cast<double>(r.healthy.segments + r.faulty.segments);
  if (segments > 0) {
    r.service_cpu_us_per_segment = r.service_cpu_s / segments * 1e6;
    r.agents_cpu_us_per_segment = r.agents_cpu_s / segments * 1e6;
  }

  auto problem = [&r](bool bad, const std::string& text) {
    if (bad) r.problems.push_back(text);
  };
  problem(r.kpis_lost > 0, fmt::format("{} UAVs lost a KPI (timed out)", r.kpis_lost));
  problem(r.healthy.duplicates > 0, fmt::format("{} duplicate KPIs", r.healthy.duplicates));
  problem(r.healthy.out_of_order > 0,
          fmt::format("{} UAVs got a KPI out of order", r.healthy.out_of_order));
  problem(r.healthy.unanswered + r.faulty.unanswered > 0,
          fmt::format("{} registrations unanswered", r.healthy.unanswered + r.faulty.unanswered));
  problem(r.healthy.rejected + r.healthy.expired + r.healthy.other_failures > 0,
          fmt::format("healthy UAVs: {} rejected, {} expired, {} other failures",
                      r.healthy.rejected, r.healthy.expired, r.healthy.other_failures));
  if (r.faulty.uavs > 0 && r.faulty.interrupted == 0 && r.faulty.unanswered == 0) {
    problem(r.faulty.expired != r.faulty.dying,
            fmt::format("faulty: {} expired, expected the {} dying ones", r.faulty.expired,
                        r.faulty.dying));
    problem(r.faulty.done != r.faulty.stalling + r.faulty.lying,
            fmt::format("faulty: {} done, expected the {} stalling and lying ones", r.faulty.done,
                        r.faulty.stalling + r.faulty.lying));
  }
  return r;
}

std::string format_report(const StressReport& r) {
  const StressOptions& o = r.options;
  std::string t;
  t += fmt::format("skylink-stress: {} UAVs ({} healthy over {} processes, {} faulty), {}{}, {}\n",
                   o.uavs, r.healthy.uavs, o.procs, r.faulty.uavs, o.clock,
                   o.clock == "realtime" ? fmt::format(" x{}", o.time_scale) : "", o.delivery);
  t += fmt::format("  registrations  accepted {}  rejected {}  unanswered {}\n",
                   r.healthy.accepted + r.faulty.accepted, r.healthy.rejected + r.faulty.rejected,
                   r.healthy.unanswered + r.faulty.unanswered);
  t += fmt::format(
      "  missions       done {}  expired {}  interrupted {}  (faulty: {} done, {} "
      "expired)\n",
      r.healthy.done, r.healthy.expired, r.healthy.interrupted, r.faulty.done, r.faulty.expired);
  t += fmt::format("  KPIs           segments {}  lost {}  duplicated {}  out of order {}\n",
                   r.healthy.segments, r.kpis_lost, r.healthy.duplicates, r.healthy.out_of_order);
  t += fmt::format("  throughput     {:.0f} segments/s over {:.1f} s (sustained median {:.0f}/s)\n",
                   r.segments_per_s, r.wall_s, r.sustained_segments_per_s);
  t += fmt::format("  loop [ms]      p50 {:.2f}  p90 {:.2f}  p99 {:.2f}  max {:.2f}\n",
                   r.loop_ms.p50, r.loop_ms.p90, r.loop_ms.p99, r.loop_ms.max);
  if (o.clock == "realtime") {
    t += fmt::format("  lateness [ms]  p50 {:.2f}  p90 {:.2f}  p99 {:.2f}  max {:.2f}\n",
                     r.late_ms.p50, r.late_ms.p90, r.late_ms.p99, r.late_ms.max);
  }
  t += fmt::format(
      "  service        CPU {:.1f} s ({:.0f} us/segment)  RSS idle {:.1f} MiB, peak "
      "{:.1f} MiB ({:.2f} KiB/UAV above idle)\n",
      r.service_cpu_s, r.service_cpu_us_per_segment, r.service_idle.rss_kib / 1024.0,
      r.service_end.peak_rss_kib / 1024.0, r.service_kib_per_uav);
  if (r.shards.size() > 1) {
    std::string each;
    for (std::size_t i = 0; i < r.shards.size(); ++i) {
      const ShardRun& s = r.shards[i];
      each += fmt::format("{}{}: {} CPU {:.1f} s", i == 0 ? "" : "  ", i, range_text(s.ids),
                          s.end.cpu_s - s.idle.cpu_s);
    }
    t += fmt::format("  shards         {}  (service: their sum)\n", each);
  }
  t += fmt::format(
      "  agents         CPU {:.1f} s ({:.0f} us/segment)  peak RSS {:.1f} MiB per "
      "process\n",
      r.agents_cpu_s, r.agents_cpu_us_per_segment, r.agents_peak_rss_kib / 1024.0);
  if (r.service_figures.source == "metrics") {
    const ServiceFigures& f = r.service_figures;
    t += fmt::format(
        "  service says   registrations accepted {}  missions done {}  expired {}  KPIs {}  "
        "commands {} of {} accepted (/metrics)\n",
        f.registrations_accepted, f.missions_done, f.missions_expired, f.kpis_published,
        f.commands_accepted, f.commands_received);
  }
  std::string dropped;
  for (const auto& [reason, n] : r.service_dropped) dropped += fmt::format(" {}={}", reason, n);
  t += fmt::format("  service drops {}\n", dropped.empty() ? " (none read)" : dropped);
  if (r.problems.empty()) {
    t += "  verdict        PASS\n";
  } else {
    for (const std::string& p : r.problems) t += fmt::format("  FAIL           {}\n", p);
  }
  return t;
}

bool write_report_files(const StressReport& r, const std::string& out, bool plot) {
  nlohmann::json j;
  const StressOptions& o = r.options;
  j["options"] = {{"uavs", o.uavs},
                  {"procs", o.procs},
                  {"faulty_pct", o.faulty_pct},
                  {"clock", o.clock},
                  {"delivery", o.delivery},
                  {"time_scale", o.time_scale},
                  {"ramp_s", o.ramp_s},
                  {"duration_s", o.duration_s},
                  {"max_segments", o.max_segments},
                  {"command_deadline_s", o.command_deadline_s},
                  {"first_uav_id", o.first_uav_id},
                  {"shards", o.shards},
                  {"udp_only", o.udp_only},
                  {"security", !o.security_dir.empty()},
                  {"domain", r.domain}};
  j["healthy"] = to_json(r.healthy);
  j["faulty"] = to_json(r.faulty);
  j["kpis"] = {{"segments", r.healthy.segments},
               {"lost", r.kpis_lost},
               {"duplicated", r.healthy.duplicates},
               {"out_of_order", r.healthy.out_of_order}};
  j["throughput"] = {{"segments_per_s", r.segments_per_s},
                     {"sustained_segments_per_s", r.sustained_segments_per_s},
                     {"wall_s", r.wall_s}};
  j["loop_ms"] = to_json(r.loop_ms);
  if (o.clock == "realtime") j["lateness_ms"] = to_json(r.late_ms);
  j["service"] = {{"idle", to_json(r.service_idle)},
                  {"end", to_json(r.service_end)},
                  {"cpu_s", r.service_cpu_s},
                  {"cpu_us_per_segment", r.service_cpu_us_per_segment},
                  {"kib_per_uav", r.service_kib_per_uav},
                  {"dropped", r.service_dropped},
                  {"figures_from", r.service_figures.source}};
  if (r.service_figures.source == "metrics") {
    const ServiceFigures& f = r.service_figures;
    j["service"]["metrics"] = {{"registrations_accepted", f.registrations_accepted},
                               {"missions_done", f.missions_done},
                               {"missions_expired", f.missions_expired},
                               {"kpis_published", f.kpis_published},
                               {"commands_received", f.commands_received},
                               {"commands_accepted", f.commands_accepted}};
  }
  j["shards"] = nlohmann::json::array();
  for (const ShardRun& s : r.shards) j["shards"].push_back(to_json(s));
  j["agents"] = {{"cpu_s", r.agents_cpu_s},
                 {"cpu_us_per_segment", r.agents_cpu_us_per_segment},
                 {"peak_rss_kib", r.agents_peak_rss_kib}};
  j["problems"] = r.problems;
  std::ofstream(out + "/stress.json") << j.dump(2) << '\n';

  {
    // Closed before gnuplot reads it: a short run's rows would still be in the buffer.
    std::ofstream csv(out + "/timeline.csv");
    csv << "t_s,segments_per_s,loop_p50_ms,loop_p99_ms\n";
    for (const TimelineRow& row : r.timeline) {
      csv << fmt::format("{},{},{},{}\n", row.t_s, row.segments, row.loop_p50_ms, row.loop_p99_ms);
    }
  }
  std::ofstream(out + "/summary.txt") << format_report(r);
  if (!plot) return true;
  // Points as well as lines: a run of one second has one row, and a line needs two.
  const std::string script = fmt::format(
      "set terminal pngcairo size 1000,700 font ',10'\n"
      "set output 'stress.png'\n"
      "set datafile separator ','\n"
      "set multiplot layout 2,1 title '{} UAVs, {} agent processes, {}'\n"
      "set ylabel 'segments/s'\nset grid\nunset key\n"
      "plot 'timeline.csv' every ::1 using 1:2 with linespoints pt 7 ps 0.5\n"
      "set xlabel 'time since the first registration [s]'\nset ylabel 'loop [ms]'\nset key\n"
      "plot 'timeline.csv' every ::1 using 1:3 with linespoints pt 7 ps 0.5 title 'p50', "
      "'' every ::1 using 1:4 with linespoints pt 7 ps 0.5 title 'p99'\n"
      "unset multiplot\n",
      o.uavs, o.procs, o.clock);
  return client::write_and_run_gnuplot(out + "/stress.gp", script);
}

}  // namespace skylink::stress
