// Healthy agents of a stress run: FleetAgent (the same code as skylink-agent) with UCB.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <thread>

#include "skylink/agent/agent_profile.hpp"
#include "skylink/agent/fleet_agent.hpp"
#include "skylink/stress/loop_log.hpp"
#include "skylink/stress/process_usage.hpp"
#include "skylink/stress/worker_result.hpp"
#include "skylink/stress/workers.hpp"

namespace skylink::stress {

namespace {

void count_outcomes(const std::vector<agent::UavResult>& results, WorkerResult& r) {
  using agent::FailureKind;
  for (const agent::UavResult& u : results) {
    r.segments += u.run.segments.size();
    if (u.accepted) {
      ++r.accepted;
    } else if (u.failure.kind == FailureKind::rejected) {
      ++r.rejected;
    } else {
      ++r.unanswered;  // timed out or interrupted before any answer
    }
    if (u.state == agent::UavState::done) {
      ++r.done;
      continue;
    }
    switch (u.failure.kind) {
      case FailureKind::none:
      case FailureKind::rejected:
        break;
      case FailureKind::expired:
        ++r.expired;
        break;
      case FailureKind::timed_out:
        if (u.accepted) ++r.timed_out;
        break;
      case FailureKind::protocol:
        ++r.out_of_order;
        break;
      case FailureKind::interrupted:
        ++r.interrupted;
        break;
      case FailureKind::internal:
        ++r.other_failures;
        break;
    }
  }
}

}  // namespace

int run_healthy_worker(const StressOptions& o, std::chrono::steady_clock::time_point run_start,
                       const std::atomic<int>& stop_signal) {
  const FleetSplit split = split_fleet(o);
  const std::uint32_t first = split.first(o, o.worker_index);
  const std::uint32_t last = split.last(o, o.worker_index);
  const agent::AgentProfile profile =
      agent::make_agent_profile(stress_scenario(o), parse_policy_spec("ucb"));

  agent::FleetConfig config;
  for (std::uint32_t id = first; id <= last; ++id) config.uav_ids.push_back(id);
  config.seed_base = profile.scenario.mission.seed;
  config.participant.domain_id = o.domain;
  config.participant.qos_file = o.qos_file;
  config.participant.overrides.udp_only = o.udp_only;  // as skylink-agent's --udp-only
  config.participant.security = stress_agent_security(o);
  config.participant.name = fmt::format("skylink-stress-agents-{}", o.worker_index);
  config.registration_ramp_s = o.ramp_s;
  // Batched: one batch per agent process, its id the process's index + 1 (0 is per-UAV).
  if (o.delivery == "batch") config.batch_id = static_cast<std::uint32_t>(o.worker_index) + 1;
  // Longer than any honest wait: a UAV that times out lost a KPI (or its registration).
  config.timeout_s = std::max(30.0, 4.0 * o.command_deadline_s);
  LoopLog loops(run_start);
  const double scale = o.clock == "realtime" ? o.time_scale : 0.0;
  config.on_loop = [&loops, scale](const msg::LinkKpi& kpi,
                                   std::chrono::steady_clock::duration loop) {
    loops.add(loop, kpi.duration_s() * scale);
  };

  agent::FleetAgent fleet(profile, std::move(config));
  std::atomic<bool> finished{false};
  std::thread watcher([&] {  // turns the coordinator's SIGTERM into a clean stop
    while (!finished) {
      if (stop_signal != 0) {
        fleet.stop(stop_signal);
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  });
  fleet.start();
  fleet.run();
  finished = true;
  watcher.join();

  WorkerResult r;
  r.index = o.worker_index;
  r.uavs = last - first + 1;
  count_outcomes(fleet.results(), r);
  const agent::FleetCounters c = fleet.counters();
  r.duplicates = c.kpi_ignored;
  r.foreign = c.kpi_foreign;
  r.commands = c.commands;
  const ProcessUsage usage = own_usage();
  r.cpu_s = usage.cpu_s;
  r.peak_rss_kib = usage.peak_rss_kib;
  write_loop_records(fmt::format("{}/loops-{}.bin", o.out, o.worker_index), loops.records());
  write_worker_result(fmt::format("{}/worker-{}.json", o.out, o.worker_index), r);
  spdlog::info("agents {}: uavs {}-{} done={} segments={}", o.worker_index, first, last, r.done,
               r.segments);
  return 0;
}

}  // namespace skylink::stress
