#include "latency_window.hpp"

#include <algorithm>
#include <cmath>

namespace skylink::netsvc {

namespace {

// Nearest-rank percentile of sorted-in-place data: the ceil(q n)-th smallest value.
double percentile(std::vector<double>& values, double q) {
  const auto n = values.size();
  std::size_t rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(n)));
  rank = std::clamp<std::size_t>(rank, 1, n);
  auto nth = values.begin() + static_cast<long>(rank - 1);
  std::nth_element(values.begin(), nth, values.end());
  return *nth;
}

}  // namespace

void LatencyWindow::add(double latency_ms) {
  const std::lock_guard lock(mutex_);
  if (samples_ms_.size() < kMaxSamples) samples_ms_.push_back(latency_ms);
}

LatencySummary LatencyWindow::peek() const {
  std::vector<double> copy;
  {
    const std::lock_guard lock(mutex_);
    copy = samples_ms_;
  }
  return summarise(std::move(copy));
}

LatencySummary LatencyWindow::take() {
  std::vector<double> samples;
  {
    const std::lock_guard lock(mutex_);
    samples.swap(samples_ms_);
  }
  return summarise(std::move(samples));
}

LatencySummary LatencyWindow::summarise(std::vector<double> samples) {
  LatencySummary summary;
  summary.count = samples.size();
  if (samples.empty()) return summary;
  summary.p50_ms = percentile(samples, 0.50);
  summary.p99_ms = percentile(samples, 0.99);
  return summary;
}

}  // namespace skylink::netsvc
