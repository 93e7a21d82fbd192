#include "fleet_log.hpp"

#include "fleet_text.hpp"

namespace skylink::netsvc {

namespace {

constexpr std::uint32_t kLogBurst = 10;  // log lines per reason and window
constexpr auto kLogWindow = std::chrono::seconds(1);

}  // namespace

FleetLog::FleetLog()
    : drops_(kLogBurst, kLogWindow),
      rejections_(kLogBurst, kLogWindow),
      withheld_(kLogBurst, kLogWindow) {}

void FleetLog::withheld(std::uint32_t uav_id, const std::string& participant, std::uint64_t held,
                        Clock::time_point now) {
  const auto decision = withheld_.check(0, now);
  auto log = logger(kRegistryLog);
  if (decision.suppressed > 0) {
    log->warn("answers withheld: {} more not logged", decision.suppressed);
  }
  if (decision.log) {
    log->warn(
        "uav={}: answer withheld: participant {} holds {} answers to rejected "
        "registrations, the most it may",
        uav_id, participant, held);
  }
}

bool FleetLog::drop_line_due(DropReason reason, Clock::time_point now) {
  const auto decision = drops_.check(static_cast<std::size_t>(reason), now);
  if (decision.suppressed > 0) {
    logger(kRegistryLog)
        ->warn("commands dropped reason={}: {} more not logged", drop_reason_name(reason),
               decision.suppressed);
  }
  return decision.log;
}

void FleetLog::rejection(std::uint32_t uav_id, std::uint16_t reason_code, const std::string& reason,
                         Clock::time_point now) {
  const auto decision = rejections_.check(reason_code < kReasonCodes ? reason_code : 0, now);
  auto log = logger(kRegistryLog);
  if (decision.suppressed > 0) {
    log->info("registration rejections reason={}: {} more not logged",
              reason_code_name(reason_code), decision.suppressed);
  }
  if (decision.log) {
    log->info("uav={}: registration rejected reason={}: {}", uav_id, reason_code_name(reason_code),
              reason);
  }
}

void FleetLog::suppressed(Clock::time_point now) {
  auto log = logger(kRegistryLog);
  const auto drops = drops_.drain(now);
  for (std::size_t r = 0; r < kDropReasons; ++r) {
    if (drops[r] > 0) {
      log->warn("commands dropped reason={}: {} more not logged",
                drop_reason_name(static_cast<DropReason>(r)), drops[r]);
    }
  }
  const auto rejections = rejections_.drain(now);
  for (std::size_t code = 0; code < kReasonCodes; ++code) {
    if (rejections[code] > 0) {
      log->info("registration rejections reason={}: {} more not logged",
                reason_code_name(static_cast<std::uint16_t>(code)), rejections[code]);
    }
  }
  const auto withheld = withheld_.drain(now);
  if (withheld[0] > 0) log->warn("answers withheld: {} more not logged", withheld[0]);
}

}  // namespace skylink::netsvc
