// FleetRegistry, part 1: construction, registrations and their answers, states, stats.
// Part 2 (fleet_flight.cpp): commands, segments, held KPIs, expiry and disposal.
#include "fleet_registry.hpp"

#include <fmt/format.h>

#include "registry_text.hpp"
#include "skylink/netsvc/loggers.hpp"
#include "skylink/statusPubSubTypes.h"

namespace skylink::netsvc {

namespace {

constexpr std::uint32_t kLogBurst = 10;  // log lines per reason and window
constexpr auto kLogWindow = std::chrono::seconds(1);

}  // namespace

FleetRegistry::FleetRegistry(RegistryLimits limits, FleetPublisher& publisher, Counters& counters,
                             ChangeNotifier& changes)
    : limits_(limits),
      publisher_(publisher),
      counters_(counters),
      changes_(changes),
      drop_log_(kLogBurst, kLogWindow),
      rejection_log_(kLogBurst, kLogWindow) {}

void FleetRegistry::set_accepting(bool accepting) {
  const std::lock_guard lock(mutex_);
  accepting_ = accepting;
}

FleetRegistry::Record* FleetRegistry::find(std::uint32_t uav_id) {
  const auto it = records_.find(uav_id);
  return it == records_.end() ? nullptr : &it->second;
}

const FleetRegistry::Record* FleetRegistry::find(std::uint32_t uav_id) const {
  const auto it = records_.find(uav_id);
  return it == records_.end() ? nullptr : &it->second;
}

FleetRegistry::Decision FleetRegistry::decide(const msg::Registration& sample,
                                              const dds::WriterGuid& writer, bool valid,
                                              const Record* record) const {
  if (!accepting_) return Decision::shutting_down;
  const bool live = record != nullptr && is_live(record->state);
  const bool same_owner = record != nullptr && dds::same_participant(writer, record->owner);
  if (live && !same_owner) return Decision::wrong_writer;
  if (record != nullptr && same_owner && (live || record->state == UavState::done) &&
      same_mission(sample, record->identity, *record->mission->plan().trajectory)) {
    return Decision::answer_again;
  }
  if (!valid) return Decision::undecided;
  if (live) return Decision::conflicting;
  const std::uint64_t live_count = state_counts_[static_cast<std::size_t>(UavState::registered)] +
                                   state_counts_[static_cast<std::size_t>(UavState::flying)];
  if (live_count >= static_cast<std::uint64_t>(limits_.max_uavs)) return Decision::capacity;
  return Decision::new_mission;
}

void FleetRegistry::answer(Decision decision, const msg::Registration& sample, Record* record) {
  const std::uint32_t id = sample.uav_id();
  switch (decision) {
    case Decision::shutting_down:
      publish_rejection(id, msg::REASON_SHUTTING_DOWN, "the service is shutting down",
                        record != nullptr);
      break;
    case Decision::wrong_writer:
      publish_rejection(id, msg::REASON_WRONG_WRITER,
                        "uav_id " + std::to_string(id) + " is flown by another participant (" +
                            prefix_text(record->owner) + ")",
                        true);
      break;
    case Decision::answer_again:
      Counters::bump(counters_.registrations_answered_again);
      record->last_activity = Clock::now();
      publish_accepted(id, *record);
      logger(kRegistryLog)->debug("uav={}: identical registration, answered again", id);
      break;
    case Decision::conflicting:
      publish_rejection(id, msg::REASON_CONFLICTING_REREGISTRATION,
                        "uav_id " + std::to_string(id) +
                            " flies another mission that is not finished (" +
                            std::string(state_name(record->state)) + ", next segment " +
                            std::to_string(record->next_segment) + ")",
                        true);
      break;
    case Decision::capacity:
      publish_rejection(id, msg::REASON_CAPACITY,
                        "the service flies its maximum of " + std::to_string(limits_.max_uavs) +
                            " UAVs (service.max_uavs)",
                        record != nullptr);
      break;
    case Decision::new_mission:
    case Decision::undecided:
      break;
  }
}

bool FleetRegistry::try_answer(const msg::Registration& sample, const dds::WriterGuid& writer,
                               bool valid) {
  const std::lock_guard lock(mutex_);
  Record* record = find(sample.uav_id());
  const Decision decision = decide(sample, writer, valid, record);
  if (decision == Decision::new_mission || decision == Decision::undecided) return false;
  answer(decision, sample, record);
  return true;
}

void FleetRegistry::reject(std::uint32_t uav_id, std::uint16_t reason_code,
                           const std::string& reason) {
  const std::lock_guard lock(mutex_);
  publish_rejection(uav_id, reason_code, reason, find(uav_id) != nullptr);
}

void FleetRegistry::admit(const msg::Registration& sample, const dds::WriterGuid& writer,
                          PreparedMission prepared) {
  const std::uint32_t id = sample.uav_id();
  const std::lock_guard lock(mutex_);
  Record* existing = find(id);
  const Decision decision = decide(sample, writer, true, existing);
  if (decision != Decision::new_mission) {
    answer(decision, sample, existing);
    return;
  }
  Record& record = existing != nullptr ? *existing : records_[id];
  if (existing != nullptr) {
    --state_counts_[static_cast<std::size_t>(record.state)];
  }
  const bool kpi_instance = existing != nullptr && record.kpi_instance;  // same key, kept
  record = Record{};
  record.state = UavState::registered;
  ++state_counts_[static_cast<std::size_t>(UavState::registered)];
  record.owner = writer;
  record.identity = prepared.identity;
  record.world = std::move(prepared.world);
  record.mission = std::move(prepared.mission);
  record.feasible_arms = record.mission->feasible_arms();
  record.kpi_instance = kpi_instance;
  record.last_activity = Clock::now();
  rejections_.erase(id);
  Counters::bump(counters_.registrations_accepted);
  publish_accepted(id, record);
  const MissionPlan& plan = record.mission->plan();
  logger(kRegistryLog)
      ->debug("uav={}: registered segments={} speeds={} altitude_m={} path_m={} owner={}", id,
              plan.segments, plan.speeds_mps.size(), plan.altitude_m, plan.trajectory->length_m(),
              prefix_text(writer));
}

void FleetRegistry::publish_accepted(std::uint32_t uav_id, const Record& record) {
  const MissionPlan& plan = record.mission->plan();
  msg::RegistrationStatus status;
  status.uav_id(uav_id);
  status.accepted(true);
  status.reason_code(msg::REASON_OK);
  status.reason("");
  status.segments(static_cast<std::uint32_t>(plan.segments));
  status.v_min_mps(plan.speeds_mps.front());
  status.v_max_mps(plan.speeds_mps.back());
  status.v_step_mps(record.identity.v_step_mps);
  publisher_.publish_status(status);
  changes_.notify();
}

void FleetRegistry::publish_rejection(std::uint32_t uav_id, std::uint16_t reason_code,
                                      const std::string& reason, bool has_record) {
  msg::RegistrationStatus status;
  status.uav_id(uav_id);
  status.accepted(false);
  status.reason_code(reason_code);
  status.reason(bounded_reason(reason));
  publisher_.publish_status(status);
  // A status instance with no record behind it is disposed after the linger time.
  if (!has_record) rejections_[uav_id] = Clock::now();
  if (reason_code < kReasonCodes) Counters::bump(counters_.rejections[reason_code]);
  const auto decision =
      rejection_log_.check(reason_code < kReasonCodes ? reason_code : 0, Clock::now());
  auto log = logger(kRegistryLog);
  if (decision.suppressed > 0) {
    log->info("registration rejections reason={}: {} more not logged",
              reason_code_name(reason_code), decision.suppressed);
  }
  if (decision.log) {
    log->info("uav={}: registration rejected reason={}: {}", uav_id, reason_code_name(reason_code),
              reason);
  }
  changes_.notify();
}

void FleetRegistry::set_state(Record& record, UavState state) {
  --state_counts_[static_cast<std::size_t>(record.state)];
  ++state_counts_[static_cast<std::size_t>(state)];
  record.state = state;
}

void FleetRegistry::finish(std::uint32_t uav_id, Record& record, UavState state,
                           Clock::time_point now) {
  set_state(record, state);
  record.finished_at = now;
  if (state == UavState::done) ++missions_done_;
  if (state == UavState::expired) ++missions_expired_;
  if (state == UavState::failed) ++missions_failed_;
  logger(kRegistryLog)->debug("uav={}: {}", uav_id, state_name(state));
}

void FleetRegistry::log_suppressed(Clock::time_point now) {
  auto log = logger(kRegistryLog);
  const auto drops = drop_log_.drain(now);
  for (std::size_t r = 0; r < kDropReasons; ++r) {
    if (drops[r] > 0) {
      log->warn("commands dropped reason={}: {} more not logged",
                drop_reason_name(static_cast<DropReason>(r)), drops[r]);
    }
  }
  const auto rejections = rejection_log_.drain(now);
  for (std::size_t code = 0; code < kReasonCodes; ++code) {
    if (rejections[code] > 0) {
      log->info("registration rejections reason={}: {} more not logged",
                reason_code_name(static_cast<std::uint16_t>(code)), rejections[code]);
    }
  }
}

void FleetRegistry::fill(ServiceStats& stats) const {
  const std::lock_guard lock(mutex_);
  stats.uavs = state_counts_;
  stats.kpis_held = held_count_;
  stats.missions_done = missions_done_;
  stats.missions_expired = missions_expired_;
  stats.missions_failed = missions_failed_;
}

std::optional<UavState> FleetRegistry::state_of(std::uint32_t uav_id) const {
  const std::lock_guard lock(mutex_);
  const Record* record = find(uav_id);
  if (record == nullptr) return std::nullopt;
  return record->state;
}

}  // namespace skylink::netsvc
