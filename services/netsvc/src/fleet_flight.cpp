// FleetRegistry, part 2: commands, segments, KPIs held for discovery, expiry and disposal.
#include <fmt/format.h>

#include <algorithm>

#include "fleet_registry.hpp"
#include "registry_text.hpp"
#include "skylink/dds/kpi_translation.hpp"
#include "skylink/netsvc/loggers.hpp"
#include "skylink/statusPubSubTypes.h"

namespace skylink::netsvc {

FleetRegistry::CommandOutcome FleetRegistry::accept_command(const msg::SpeedCommand& command,
                                                            const dds::WriterGuid& writer,
                                                            Clock::time_point received) {
  const std::lock_guard lock(mutex_);
  // `detail` only runs when the rate limit lets the line through.
  const auto drop = [&](DropReason reason, const auto& detail) -> CommandOutcome {
    Counters::bump(counters_.commands_dropped[static_cast<std::size_t>(reason)]);
    if (log_drop(reason, received)) {
      logger(kRegistryLog)
          ->warn("uav={} seg={}: command dropped reason={} speed_mps={}: {}", command.uav_id(),
                 command.segment_index(), drop_reason_name(reason), command.speed_mps(), detail());
    }
    return reason;
  };
  if (!accepting_) {
    return drop(DropReason::shutting_down, [] { return "the service is shutting down"; });
  }
  Record* record = find(command.uav_id());
  if (record == nullptr) return drop(DropReason::unknown, [] { return "no such UAV"; });
  if (!dds::same_participant(writer, record->owner)) {
    return drop(DropReason::wrong_writer, [&] {
      return "writer " + dds::to_string(writer) + " is not of the registering participant " +
             prefix_text(record->owner);
    });
  }
  if (!is_live(record->state)) {
    return drop(DropReason::done,
                [&] { return std::string("the UAV is ") + state_name(record->state); });
  }
  if (record->busy) {
    return drop(DropReason::wrong_segment,
                [&] { return fmt::format("segment {} is in flight", record->next_segment); });
  }
  if (command.segment_index() != record->next_segment) {
    return drop(DropReason::wrong_segment,
                [&] { return fmt::format("expected seg={}", record->next_segment); });
  }
  const std::vector<double>& speeds = record->mission->plan().speeds_mps;
  const std::optional<std::size_t> arm = dds::arm_of_speed(speeds, command.speed_mps());
  const auto& feasible = record->feasible_arms;
  if (!arm || !std::binary_search(feasible.begin(), feasible.end(), *arm)) {
    return drop(DropReason::bad_speed, [&] {
      const dds::NextSpeedRange range = dds::next_speed_range(speeds, feasible);
      return fmt::format("{}; feasible [{}, {}] m/s",
                         arm ? "a speed of the set, not reachable under a_max"
                             : "not a speed of the set (within 1e-9)",
                         range.v_lo_mps, range.v_hi_mps);
    });
  }
  record->busy = true;
  ++busy_count_;
  Counters::bump(counters_.commands_accepted);
  SegmentTicket ticket;
  ticket.uav_id = command.uav_id();
  ticket.segment_index = command.segment_index();
  ticket.arm = *arm;
  ticket.received = received;
  ticket.mission = record->mission.get();
  ticket.world = record->world;
  return ticket;
}

bool FleetRegistry::log_drop(DropReason reason, Clock::time_point now) {
  const auto decision = drop_log_.check(static_cast<std::size_t>(reason), now);
  if (decision.suppressed > 0) {
    logger(kRegistryLog)
        ->warn("commands dropped reason={}: {} more not logged", drop_reason_name(reason),
               decision.suppressed);
  }
  return decision.log;
}

bool FleetRegistry::complete_segment(const SegmentTicket& ticket, const msg::LinkKpi& kpi,
                                     std::vector<std::size_t> next_feasible_arms) {
  {
    const std::lock_guard lock(mutex_);
    Record* record = find(ticket.uav_id);
    if (record == nullptr || !record->busy) return false;  // cannot happen: busy records stay
    const Clock::time_point now = Clock::now();
    if (!publisher_.kpi_reader_of(record->owner)) {
      record->held = std::make_unique<HeldKpi>(
          HeldKpi{kpi, std::move(next_feasible_arms), ticket.segment_index, now});
      ++held_count_;
      changes_.notify();
      logger(kRegistryLog)
          ->info("uav={} seg={}: KPI held until the agent's link_kpi reader is matched",
                 ticket.uav_id, ticket.segment_index);
      return false;
    }
    publish_segment(ticket.uav_id, *record, kpi, std::move(next_feasible_arms), now);
  }
  idle_cv_.notify_all();
  changes_.notify();
  return true;
}

void FleetRegistry::publish_segment(std::uint32_t uav_id, Record& record, const msg::LinkKpi& kpi,
                                    std::vector<std::size_t> next_feasible_arms,
                                    Clock::time_point now) {
  record.busy = false;
  --busy_count_;
  if (record.held) --held_count_;
  record.held.reset();
  record.next_segment = kpi.segment_index() + 1;
  record.feasible_arms = std::move(next_feasible_arms);
  record.last_activity = now;
  if (kpi.done()) {
    finish(uav_id, record, UavState::done, now);
  } else if (record.state == UavState::registered) {
    set_state(record, UavState::flying);
  }
  // The record moves on before the write: the agent's next command may arrive before write()
  // returns.
  if (publisher_.publish_kpi(kpi)) {
    record.kpi_instance = true;
    Counters::bump(counters_.kpis_published);
  }
}

void FleetRegistry::release_held(const dds::WriterGuid& participant) {
  bool released = false;
  {
    const std::lock_guard lock(mutex_);
    const Clock::time_point now = Clock::now();
    for (auto& [id, record] : records_) {
      if (!record.held || !dds::same_participant(record.owner, participant)) continue;
      HeldKpi held = std::move(*record.held);
      publish_segment(id, record, held.kpi, std::move(held.next_feasible_arms), now);
      released = true;
    }
  }
  if (released) {
    idle_cv_.notify_all();
    changes_.notify();
  }
}

void FleetRegistry::release_all_held() {
  {
    const std::lock_guard lock(mutex_);
    const Clock::time_point now = Clock::now();
    for (auto& [id, record] : records_) {
      if (!record.held) continue;
      HeldKpi held = std::move(*record.held);
      publish_segment(id, record, held.kpi, std::move(held.next_feasible_arms), now);
    }
  }
  idle_cv_.notify_all();
  changes_.notify();
}

void FleetRegistry::fail_segment(const SegmentTicket& ticket, const std::string& error) {
  {
    const std::lock_guard lock(mutex_);
    Record* record = find(ticket.uav_id);
    if (record == nullptr || !record->busy) return;
    record->busy = false;
    --busy_count_;
    finish(ticket.uav_id, *record, UavState::failed, Clock::now());
    logger(kRegistryLog)
        ->error("uav={} seg={}: failed: {}", ticket.uav_id, ticket.segment_index, error);
    msg::RegistrationStatus status;
    status.uav_id(ticket.uav_id);
    status.accepted(false);
    status.reason_code(msg::REASON_INTERNAL_ERROR);
    status.reason(
        bounded_reason(fmt::format("segment {} failed: {}", ticket.segment_index, error)));
    publisher_.publish_status(status);
    Counters::bump(counters_.rejections[msg::REASON_INTERNAL_ERROR]);
  }
  idle_cv_.notify_all();
  changes_.notify();
}

void FleetRegistry::expire_and_dispose(Clock::time_point now) {
  bool changed = false;
  {
    const std::lock_guard lock(mutex_);
    for (auto it = records_.begin(); it != records_.end();) {
      const std::uint32_t id = it->first;
      Record& record = it->second;
      if (record.held && now - record.held->since >= limits_.command_deadline) {
        // No reader of the agent matched within the deadline: the KPI goes out regardless,
        // and the UAV expires after another deadline unless a command comes.
        logger(kRegistryLog)
            ->warn(
                "uav={} seg={}: no link_kpi reader of the agent after {} s; KPI published "
                "anyway",
                id, record.held->segment_index,
                std::chrono::duration<double>(limits_.command_deadline).count());
        HeldKpi held = std::move(*record.held);
        publish_segment(id, record, held.kpi, std::move(held.next_feasible_arms), now);
        changed = true;
      }
      if (is_live(record.state) && !record.busy &&
          now - record.last_activity >= limits_.command_deadline) {
        finish(id, record, UavState::expired, now);
        const double silent_s = std::chrono::duration<double>(now - record.last_activity).count();
        msg::RegistrationStatus status;
        status.uav_id(id);
        status.accepted(false);
        status.reason_code(msg::REASON_EXPIRED);
        status.reason(bounded_reason(fmt::format(
            "no valid command for segment {} within {} s (service.command_deadline_s)",
            record.next_segment, std::chrono::duration<double>(limits_.command_deadline).count())));
        publisher_.publish_status(status);
        Counters::bump(counters_.rejections[msg::REASON_EXPIRED]);
        // No KPI is due any more; the status instance stays for the linger time so that a
        // live but slow agent still reads REASON_EXPIRED.
        if (record.kpi_instance) publisher_.dispose_kpi(id);
        record.kpi_instance = false;
        logger(kRegistryLog)
            ->info("uav={} seg={}: expired after {:.3f} s of silence", id, record.next_segment,
                   silent_s);
        changed = true;
      } else if (!is_live(record.state) && now - record.finished_at >= limits_.linger) {
        if (record.kpi_instance) publisher_.dispose_kpi(id);
        publisher_.dispose_status(id);
        --state_counts_[static_cast<std::size_t>(record.state)];
        logger(kRegistryLog)->debug("uav={}: {} instances disposed", id, state_name(record.state));
        it = records_.erase(it);
        changed = true;
        continue;
      }
      ++it;
    }
    for (auto it = rejections_.begin(); it != rejections_.end();) {
      if (now - it->second < limits_.linger) {
        ++it;
        continue;
      }
      if (find(it->first) == nullptr) publisher_.dispose_status(it->first);
      it = rejections_.erase(it);
    }
  }
  if (changed) changes_.notify();
}

bool FleetRegistry::wait_idle(Clock::time_point deadline) {
  std::unique_lock lock(mutex_);
  return idle_cv_.wait_until(lock, deadline, [this] { return busy_count_ == 0; });
}

void FleetRegistry::dispose_all() {
  {
    const std::lock_guard lock(mutex_);
    for (auto& [id, record] : records_) {
      if (record.kpi_instance) publisher_.dispose_kpi(id);
      publisher_.dispose_status(id);
    }
    for (const auto& [id, since] : rejections_) {
      if (find(id) == nullptr) publisher_.dispose_status(id);
    }
    records_.clear();
    rejections_.clear();
    state_counts_.fill(0);
    busy_count_ = 0;
    held_count_ = 0;
  }
  changes_.notify();
}

}  // namespace skylink::netsvc
