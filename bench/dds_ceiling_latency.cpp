#include "dds_ceiling_latency.hpp"

#include <cmath>

namespace skylink::ceiling {

namespace {

const double kLogStep = std::log(1.01);

std::size_t bucket_of(double us) {
  if (!(us >= 1.0)) return 0;
  const double b = std::floor(std::log(us) / kLogStep) + 1.0;
  return b >= static_cast<double>(LatencyHistogram::kBuckets) ? LatencyHistogram::kBuckets - 1
                                                              : static_cast<std::size_t>(b);
}

double middle_us(std::size_t bucket) {
  if (bucket == 0) return 0.5;
  return std::exp((static_cast<double>(bucket) - 0.5) * kLogStep);
}

double top_us(std::size_t bucket) {
  return std::exp(static_cast<double>(bucket) * kLogStep);
}

}  // namespace

void LatencyHistogram::add(std::chrono::steady_clock::duration loop) {
  const double us = std::chrono::duration<double, std::micro>(loop).count();
  counts_[bucket_of(us)].fetch_add(1, std::memory_order_relaxed);
}

void LatencyHistogram::merge(const nlohmann::json& counts) {
  for (const nlohmann::json& pair : counts) {
    const auto bucket = pair.at(0).get<std::size_t>();
    if (bucket >= kBuckets) continue;
    counts_[bucket].fetch_add(pair.at(1).get<std::uint64_t>(), std::memory_order_relaxed);
  }
}

nlohmann::json LatencyHistogram::to_json() const {
  nlohmann::json j = nlohmann::json::array();
  for (std::size_t b = 0; b < kBuckets; ++b) {
    const std::uint64_t n = counts_[b].load(std::memory_order_relaxed);
    if (n > 0) j.push_back({b, n});
  }
  return j;
}

LatencySummary LatencyHistogram::summary() const {
  std::vector<std::uint64_t> counts(kBuckets);
  LatencySummary s;
  for (std::size_t b = 0; b < kBuckets; ++b) {
    counts[b] = counts_[b].load(std::memory_order_relaxed);
    s.count += counts[b];
  }
  if (s.count == 0) return s;
  // Nearest rank: the smallest value with at least ceil(p * count) values at or below it.
  const auto at_rank = [&](double p) {
    const auto rank = static_cast<std::uint64_t>(std::ceil(p * static_cast<double>(s.count)));
    std::uint64_t seen = 0;
    for (std::size_t b = 0; b < kBuckets; ++b) {
      seen += counts[b];
      if (seen >= rank && counts[b] > 0) return middle_us(b) / 1e3;
    }
    return 0.0;
  };
  s.p50_ms = at_rank(0.50);
  s.p90_ms = at_rank(0.90);
  s.p99_ms = at_rank(0.99);
  for (std::size_t b = kBuckets; b-- > 0;) {
    if (counts[b] > 0) {
      s.max_ms = top_us(b) / 1e3;
      break;
    }
  }
  return s;
}

}  // namespace skylink::ceiling
