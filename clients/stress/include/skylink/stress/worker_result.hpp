// What one agent process of a stress run reports to the coordinator (worker-<i>.json).
#pragma once

#include <cstdint>
#include <string>

namespace skylink::stress {

struct WorkerResult {
  int index = 0;
  std::string kind = "healthy";  // healthy | faulty
  std::uint64_t uavs = 0;
  std::uint64_t accepted = 0;    // registrations the service accepted
  std::uint64_t rejected = 0;    // ... refused (RegistrationStatus accepted = false)
  std::uint64_t unanswered = 0;  // ... with no answer at all
  std::uint64_t done = 0;
  std::uint64_t expired = 0;       // the service expired the UAV
  std::uint64_t timed_out = 0;     // the agent heard nothing for its timeout: a KPI lost
  std::uint64_t out_of_order = 0;  // a KPI for another segment than the one commanded
  std::uint64_t other_failures = 0;
  std::uint64_t interrupted = 0;  // still flying when the run was stopped
  std::uint64_t segments = 0;     // KPIs taken by the learners
  std::uint64_t duplicates = 0;   // KPIs seen twice (or of another flight)
  std::uint64_t foreign = 0;      // KPIs of UAVs this process does not host
  std::uint64_t commands = 0;
  std::uint64_t bad_commands = 0;  // faulty: commands sent on purpose outside the feasible set
  // Faulty process: how its UAVs behaved, by behaviour.
  std::uint64_t dying = 0, stalling = 0, lying = 0;
  double cpu_s = 0.0;
  double peak_rss_kib = 0.0;
};

void write_worker_result(const std::string& path, const WorkerResult& result);
WorkerResult read_worker_result(const std::string& path);  // throws std::runtime_error

}  // namespace skylink::stress
