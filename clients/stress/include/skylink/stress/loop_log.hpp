// What an agent process of the stress run measures: one record per lock-step loop (command
// written -> its KPI taken), with the time since the run's start, so that the coordinator can
// merge the processes into percentiles and time series. Thread-safe, append-only.
#pragma once

#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

namespace skylink::stress {

struct LoopRecord {
  float t_s = 0.0F;      // [s] when the KPI was taken, since the run's start
  float loop_us = 0.0F;  // [us] command write -> KPI take
  float late_us = 0.0F;  // [us] realtime: loop - the segment's scheduled wall duration
};

class LoopLog {
 public:
  explicit LoopLog(std::chrono::steady_clock::time_point run_start) : start_(run_start) {}
  void add(std::chrono::steady_clock::duration loop, double scheduled_s);
  std::vector<LoopRecord> records() const;

 private:
  std::chrono::steady_clock::time_point start_;
  mutable std::mutex mutex_;
  std::vector<LoopRecord> records_;
};

// Binary file: the records as they are in memory (three float32 each, native byte order).
void write_loop_records(const std::string& path, const std::vector<LoopRecord>& records);
std::vector<LoopRecord> read_loop_records(const std::string& path);

}  // namespace skylink::stress
