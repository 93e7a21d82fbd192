#include "skylink/netsvc/service_stats.hpp"

#include <fmt/format.h>

#include <numeric>

namespace skylink::netsvc {

const char* state_name(UavState state) {
  switch (state) {
    case UavState::registered:
      return "registered";
    case UavState::flying:
      return "flying";
    case UavState::done:
      return "done";
    case UavState::failed:
      return "failed";
    case UavState::expired:
      return "expired";
  }
  return "?";
}

const char* drop_reason_name(DropReason reason) {
  switch (reason) {
    case DropReason::unknown:
      return "unknown";
    case DropReason::done:
      return "done";
    case DropReason::wrong_segment:
      return "wrong_segment";
    case DropReason::bad_speed:
      return "bad_speed";
    case DropReason::wrong_writer:
      return "wrong_writer";
    case DropReason::shutting_down:
      return "shutting_down";
    case DropReason::batch_duplicate:
      return "batch_duplicate";
    case DropReason::batch_bound:
      return "batch_bound";
    case DropReason::wrong_batch:
      return "wrong_batch";
  }
  return "?";
}

std::uint64_t ServiceStats::dropped_total() const {
  return std::accumulate(commands_dropped.begin(), commands_dropped.end(), std::uint64_t{0});
}

std::string format_summary(const ServiceStats& now, const ServiceStats& previous, double period_s,
                           const LatencySummary& latency) {
  const auto rate = [period_s](std::uint64_t a, std::uint64_t b) {
    return period_s > 0.0 && a >= b ? static_cast<double>(a - b) / period_s : 0.0;
  };
  std::string line = "uavs";
  for (std::size_t s = 0; s < kUavStates; ++s) {
    line += fmt::format(" {}={}", state_name(static_cast<UavState>(s)), now.uavs[s]);
  }
  line += fmt::format(" (since start: done={} expired={} failed={})", now.missions_done,
                      now.missions_expired, now.missions_failed);
  line +=
      fmt::format(" kpi/s={:.1f} cmd/s={:.1f}", rate(now.kpis_published, previous.kpis_published),
                  rate(now.commands_received, previous.commands_received));
  line += fmt::format(" loop_p50_ms={:.3f} loop_p99_ms={:.3f} loops={}", latency.p50_ms,
                      latency.p99_ms, latency.count);
  std::uint64_t rejected = 0;
  for (std::size_t code = 1; code < kReasonCodes; ++code) rejected += now.rejections[code];
  line +=
      fmt::format(" registrations accepted={} rejected={}", now.registrations_accepted, rejected);
  line +=
      fmt::format(" batches in={} out={}", now.command_batches_received, now.kpi_batches_published);
  line +=
      fmt::format(" resumed replayed={} superseded={}", now.commands_replayed, now.kpis_superseded);
  line += " dropped";
  for (std::size_t r = 0; r < kDropReasons; ++r) {
    line += fmt::format(" {}={}", drop_reason_name(static_cast<DropReason>(r)),
                        now.commands_dropped[r]);
  }
  return line;
}

}  // namespace skylink::netsvc
