// The fleet's rate-limited log lines: dropped commands and rejected registrations, at most
// 10 lines per reason and second; the rest are counted and reported in one line ("N more not
// logged") when the reason's next window opens or at the periodic summary. Thread-safe.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

#include "rate_limited_log.hpp"
#include "skylink/netsvc/loggers.hpp"
#include "skylink/netsvc/service_stats.hpp"

namespace skylink::netsvc {

class FleetLog {
 public:
  using Clock = std::chrono::steady_clock;

  FleetLog();

  // "uav=.. seg=..: command dropped reason=.. speed_mps=..: <detail>"; `detail()` runs only
  // when the line is written.
  template <class Detail>
  void drop(std::uint32_t uav_id, std::uint32_t segment_index, double speed_mps, DropReason reason,
            Clock::time_point now, const Detail& detail) {
    if (!drop_line_due(reason, now)) return;
    logger(kRegistryLog)
        ->warn("uav={} seg={}: command dropped reason={} speed_mps={}: {}", uav_id, segment_index,
               drop_reason_name(reason), speed_mps, detail());
  }

  // "uav=..: registration rejected reason=..: <reason>".
  void rejection(std::uint32_t uav_id, std::uint16_t reason_code, const std::string& reason,
                 Clock::time_point now);

  // "uav=..: answer withheld: participant <prefix> holds <n> answers to rejected
  // registrations (the most it may)"; one kind of line, limited like the others.
  void withheld(std::uint32_t uav_id, const std::string& participant, std::uint64_t held,
                Clock::time_point now);

  // Logs how many lines the limits held back since the last call.
  void suppressed(Clock::time_point now);

 private:
  bool drop_line_due(DropReason reason, Clock::time_point now);

  RateLimitedLog<kDropReasons> drops_;
  RateLimitedLog<kReasonCodes> rejections_;
  RateLimitedLog<1> withheld_;
};

}  // namespace skylink::netsvc
