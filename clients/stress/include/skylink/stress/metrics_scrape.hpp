// skylink-stress reads the service's figures from its Prometheus endpoint
// (service.metrics_listen), not from its log: a free port on loopback for each service, one
// scrape at the end of the run, and the text format parsed into series.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>

namespace skylink::stress {

// A TCP port on 127.0.0.1 that was free a moment ago (bound to port 0, then closed); 0 if none.
int free_loopback_port();

// GET http://127.0.0.1:<port><path>: the body of a 200 answer, or nullopt (no connection, no
// answer within the timeout, another status).
std::optional<std::string> http_get_loopback(int port, const std::string& path,
                                             std::chrono::milliseconds timeout);

// Prometheus text exposition format: "name{labels} value" per line (comments skipped), keyed by
// the text before the value, e.g. `skylink_commands_dropped_total{reason="bad_speed"}`.
using MetricSeries = std::map<std::string, double>;
MetricSeries parse_prometheus_text(const std::string& text);

// skylink_commands_dropped_total by reason, as the summary line names them.
std::map<std::string, std::uint64_t> dropped_counts(const MetricSeries& series);

// A series' value, 0 if absent.
double series_value(const MetricSeries& series, const std::string& key);

}  // namespace skylink::stress
