// The service's Prometheus endpoint (service.metrics_listen, off by default): the counters of
// the summary line, read from ServiceStats at every scrape so that the two never disagree,
// plus two histograms of the hot path, the segment's compute time and the loop latency.
// Served by prometheus-cpp's exposer (civetweb) on its own threads, never the DDS or worker
// threads. docs/deploy.md, "Metrics", lists every series.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "skylink/netsvc/service_stats.hpp"

namespace prometheus {
class Exposer;
class Histogram;
class Registry;
}  // namespace prometheus

namespace skylink::netsvc {

struct MetricsSource {
  std::function<ServiceStats()> stats;
  std::string shard;  // service.shard_uav_ids, "" = every uav_id
  int max_uavs = 0;
};

class ServiceMetrics {
 public:
  // Listens on `listen` (ADDRESS:PORT; port 0 = any free one). Throws std::runtime_error
  // naming the address when it cannot.
  ServiceMetrics(const std::string& listen, MetricsSource source);
  ~ServiceMetrics();
  ServiceMetrics(const ServiceMetrics&) = delete;
  ServiceMetrics& operator=(const ServiceMetrics&) = delete;

  // From the workers: thread-safe.
  void observe_segment_compute_s(double seconds);
  void observe_loop_s(double seconds);

  int port() const;

 private:
  class StatsCollectable;
  std::shared_ptr<StatsCollectable> stats_;
  std::shared_ptr<prometheus::Registry> registry_;
  prometheus::Histogram* compute_ = nullptr;  // owned by registry_
  prometheus::Histogram* loop_ = nullptr;
  std::unique_ptr<prometheus::Exposer> exposer_;  // last: stops serving first
};

}  // namespace skylink::netsvc
