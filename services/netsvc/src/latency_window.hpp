// Loop latencies (command receipt -> KPI written) of the current summary period, and their
// p50 / p99. Bounded: past kMaxSamples in one period further latencies are not kept.
#pragma once

#include <cstddef>
#include <mutex>
#include <vector>

#include "skylink/netsvc/service_stats.hpp"

namespace skylink::netsvc {

class LatencyWindow {
 public:
  static constexpr std::size_t kMaxSamples = std::size_t{1} << 20;

  void add(double latency_ms);
  // The period's summary; take() also starts a new period.
  LatencySummary peek() const;
  LatencySummary take();

 private:
  static LatencySummary summarise(std::vector<double> samples);

  mutable std::mutex mutex_;
  std::vector<double> samples_ms_;
};

}  // namespace skylink::netsvc
