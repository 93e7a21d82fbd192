// Loop latencies (command written -> its KPI taken) as a histogram with logarithmic buckets,
// 1 % wide: memory stays fixed whatever the run's size (up to 10^10 segments), the agent
// processes' histograms add up in the coordinator, and a percentile is within 0.5 % of the
// exact nearest-rank value. Adding is lock-free, from any thread.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

namespace skylink::ceiling {

struct LatencySummary {
  std::uint64_t count = 0;
  double p50_ms = 0.0, p90_ms = 0.0, p99_ms = 0.0, max_ms = 0.0;
};

class LatencyHistogram {
 public:
  // Bucket 0: below 1 us; bucket b >= 1: [1.01^(b-1), 1.01^b) us. 2400 buckets reach 6 hours.
  static constexpr std::size_t kBuckets = 2400;

  void add(std::chrono::steady_clock::duration loop);
  // Adds another histogram's counts (as written by to_json).
  void merge(const nlohmann::json& counts);
  // Sparse [[bucket, count], ...].
  nlohmann::json to_json() const;
  // Nearest rank, each bucket at its geometric middle; max is the highest bucket's top.
  LatencySummary summary() const;

 private:
  std::array<std::atomic<std::uint64_t>, kBuckets> counts_{};
};

}  // namespace skylink::ceiling
