// The run's figures, from the children's result files: segments/s over the steady part (the
// first command to the last KPI, over all agent processes), loop latency percentiles, CPU per
// segment of the service and of the agents, and every KPI that was lost, repeated or
// reordered. One human line, and the --json object.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dds_ceiling_latency.hpp"
#include "dds_ceiling_options.hpp"

namespace skylink::ceiling {

struct CeilingReport {
  CeilingOptions options;
  std::uint64_t kpis_expected = 0;  // uavs x segments
  std::uint64_t kpis = 0;           // taken once and in order, over all agents
  std::uint64_t commands = 0;       // taken by the service
  // The service's command reader's SampleRejectedStatus / SampleLostStatus totals.
  std::uint64_t commands_rejected = 0, commands_lost = 0;
  int commands_rejected_last_reason = 0;  // 1 instances, 2 samples, 3 samples per instance
  double wall_s = 0.0;                    // first command -> last KPI
  double segments_per_s = 0.0;
  LatencySummary loop;
  // Steady part: the service from every match to the stop, the agents from the start to
  // their last KPI. "process": as skylink-stress counts them (the service from its endpoints'
  // creation, each agent over its whole life).
  double service_cpu_s = 0.0, agents_cpu_s = 0.0;
  double service_cpu_us_per_segment = 0.0, agent_cpu_us_per_segment = 0.0;
  double service_process_cpu_us_per_segment = 0.0, agent_process_cpu_us_per_segment = 0.0;
  std::vector<std::string> problems;  // empty = every KPI once, in order
};

// `service` and `agents[i]` as run_service and run_agent write them.
CeilingReport build_report(const CeilingOptions& options, const nlohmann::json& service,
                           const std::vector<nlohmann::json>& agents);

std::string format_report_line(const CeilingReport& report);
nlohmann::json report_json(const CeilingReport& report);

}  // namespace skylink::ceiling
