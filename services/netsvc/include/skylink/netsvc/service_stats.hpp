// What the service counts: UAVs by state, registrations by outcome, commands by outcome
// (dropped ones by reason), KPIs. A snapshot, for the periodic summary and for tests.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

namespace skylink::netsvc {

// A UAV's life: registered -> flying -> done, or failed (internal error) / expired (its agent
// went silent past the command deadline).
enum class UavState : std::uint8_t { registered, flying, done, failed, expired };
inline constexpr std::size_t kUavStates = 5;
const char* state_name(UavState state);
inline bool is_live(UavState state) {
  return state == UavState::registered || state == UavState::flying;
}

// Why a SpeedCommand was dropped (never clamped):
//   unknown        no UAV with that uav_id
//   done           the UAV is finished (done, failed or expired)
//   wrong_segment  not the next segment (or the previous segment's KPI is not out yet)
//   bad_speed      not a speed of the set within 1e-9, or not feasible from the current speed
//   wrong_writer   not from the participant that registered the UAV
//   shutting_down  the service is stopping and flies no new segment
// and, for the entries of a SpeedCommandBatch (batch.idl; the other entries are served):
//   batch_duplicate  the uav_id comes more than once in the sample: all its entries
//   batch_bound      an entry past MAX_BATCH_UAVS
//   wrong_batch      the UAV was not registered in this batch (another batch_id, or the
//                    per-UAV topics), or the sample's batch_id is 0
enum class DropReason : std::uint8_t {
  unknown,
  done,
  wrong_segment,
  bad_speed,
  wrong_writer,
  shutting_down,
  batch_duplicate,
  batch_bound,
  wrong_batch
};
inline constexpr std::size_t kDropReasons = 9;
const char* drop_reason_name(DropReason reason);

inline constexpr std::size_t kReasonCodes =
    10;  // RegistrationStatus REASON_OK .. REASON_RESUME_CONFLICT

struct ServiceStats {
  std::array<std::uint64_t, kUavStates> uavs{};  // UAVs the service holds now, by state
  std::uint64_t registrations_received = 0;
  std::uint64_t registrations_accepted = 0;  // new missions (answers again not counted)
  std::uint64_t registrations_answered_again = 0;
  // RegistrationStatus samples with accepted = false, by reason code: rejected registrations,
  // and the REASON_EXPIRED / REASON_INTERNAL_ERROR statuses of UAVs that expired or failed.
  std::array<std::uint64_t, kReasonCodes> rejections{};
  std::uint64_t commands_received = 0;
  std::uint64_t commands_accepted = 0;
  std::array<std::uint64_t, kDropReasons> commands_dropped{};
  std::uint64_t kpis_published = 0;  // per-UAV samples, and entries of batch samples
  // Resume: commands flown from a kept history (after the segment in flight, or come before
  // the registration), and KPIs not written because the owner's next command was here.
  std::uint64_t commands_replayed = 0;
  std::uint64_t kpis_superseded = 0;
  std::uint64_t command_batches_received = 0;  // valid SpeedCommandBatch samples
  std::uint64_t kpi_batches_published = 0;     // LinkKpiBatch samples written
  // Rejections not written: the registering participant held its maximum of answers that are
  // not a UAV's own (StoreLimits::max_loose_answers_per_participant).
  std::uint64_t answers_withheld = 0;
  std::uint64_t kpis_held = 0;         // now: flown, waiting for a link_kpi reader of the agent
  std::uint64_t missions_done = 0;     // since start
  std::uint64_t missions_expired = 0;  // since start
  std::uint64_t missions_failed = 0;   // since start

  std::uint64_t in(UavState state) const { return uavs[static_cast<std::size_t>(state)]; }
  std::uint64_t dropped(DropReason reason) const {
    return commands_dropped[static_cast<std::size_t>(reason)];
  }
  std::uint64_t dropped_total() const;
  std::uint64_t rejected(std::uint16_t reason_code) const {
    return reason_code < kReasonCodes ? rejections[reason_code] : 0;
  }
};

// Loop latency (command receipt -> KPI written) over a period.
struct LatencySummary {
  std::uint64_t count = 0;
  double p50_ms = 0.0;
  double p99_ms = 0.0;
};

// The periodic one-line summary:
//   "uavs registered=.. flying=.. done=.. failed=.. expired=.. (since start: done=..
//    expired=.. failed=..) kpi/s=.. cmd/s=.. loop_p50_ms=.. loop_p99_ms=.. loops=..
//    registrations accepted=.. rejected=.. batches in=.. out=.. resumed replayed=..
//    superseded=.. dropped unknown=.. done=.. wrong_segment=.. bad_speed=..
//    wrong_writer=.. shutting_down=.. batch_duplicate=.. batch_bound=.. wrong_batch=.."
// UAVs by state are those the service holds now (finished ones until their linger ends).
// Rates and latencies are over the period (`period_s`, deltas `previous` -> `now`); drop
// counts, registrations (accepted: new missions; rejected: statuses with accepted = false,
// expiries included, as skylink_rejections_total) and batch sample counts (in:
// SpeedCommandBatch taken, out: LinkKpiBatch written) and the resume counts
// (commands_replayed, kpis_superseded) are totals since start.
std::string format_summary(const ServiceStats& now, const ServiceStats& previous, double period_s,
                           const LatencySummary& latency);

}  // namespace skylink::netsvc
