#include "fleet_store.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <exception>
#include <stdexcept>

#include "fleet_text.hpp"
#include "skylink/dds/kpi_translation.hpp"
#include "skylink/netsvc/loggers.hpp"
#include "skylink/statusPubSubTypes.h"

namespace skylink::netsvc {

namespace {

std::uint32_t uav_of(const FleetEvent& event) {
  return std::visit([](const auto& e) { return e.uav_id; }, event);
}

double seconds_of(std::chrono::steady_clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

}  // namespace

FleetStore::FleetStore(FleetPublisher& publisher, Counters& counters, ChangeNotifier& changes,
                       Now now)
    : publisher_(publisher), counters_(counters), changes_(changes), now_(std::move(now)) {}

FleetStore::Record* FleetStore::find(Stripe& stripe, std::uint32_t uav_id) {
  const auto it = stripe.records.find(uav_id);
  return it == stripe.records.end() ? nullptr : &it->second;
}

FleetStore::Record* FleetStore::find_ticket(Stripe& stripe, const SegmentTicket& ticket) {
  Record* record = find(stripe, ticket.uav_id);
  // A busy record is never replaced (only finished ones are) nor disposed (it is live), so
  // this only fails after dispose_all.
  if (record == nullptr || record->generation != ticket.generation || !record->busy) {
    return nullptr;
  }
  return record;
}

void FleetStore::publish_outbox(Stripe& stripe, std::unique_lock<std::mutex> lock) {
  if (stripe.publishing) return;  // that thread writes ours too, after its own
  stripe.publishing = true;
  while (!stripe.outbox.empty()) {
    stripe.sending.swap(stripe.outbox);
    lock.unlock();
    for (const FleetEvent& event : stripe.sending) {
      bool written = false;
      try {
        written = publisher_.publish(event);
      } catch (const std::exception& e) {
        logger(kRegistryLog)->error("uav={}: publishing failed: {}", uav_of(event), e.what());
      }
      if (written && std::holds_alternative<SegmentKpi>(event)) {
        Counters::bump(counters_.kpis_published);
      }
    }
    stripe.sending.clear();
    changes_.notify();
    lock.lock();
  }
  stripe.publishing = false;
}

std::uint64_t FleetStore::live_count() const {
  return state_counts_[static_cast<std::size_t>(UavState::registered)].load() +
         state_counts_[static_cast<std::size_t>(UavState::flying)].load();
}

Admission FleetStore::answer(const RegistrationRequest& request) {
  const std::uint32_t id = request.uav_id;
  Stripe& stripe = stripe_of(id);
  std::unique_lock lock(stripe.mutex);
  Record* record = find(stripe, id);
  AdmissionFacts facts;
  facts.accepting = accepting_.load();
  facts.allocation_applies = request.allocation_applies;
  facts.identity = request.identity;
  facts.allocated_to = request.allocated_to;
  facts.fields_ok = request.fields_ok;
  facts.live_count = live_count();
  facts.max_uavs = limits_.max_uavs;
  facts.registrant = request.writer;
  facts.participant_live_count = live_of_participant(request.writer);
  facts.max_uavs_per_participant = limits_.max_uavs_per_participant;
  facts.live_path_vertices = live_path_vertices_.load();
  facts.path_vertices = request.path_vertices;
  facts.max_live_path_vertices = limits_.max_live_path_vertices;
  if (record != nullptr) {
    facts.existing = record->state;
    facts.same_owner = dds::same_participant(request.writer, record->owner);
    // same_mission compares waypoints: only where it decides something.
    facts.same_mission =
        facts.same_owner && (is_live(record->state) || record->state == UavState::done) &&
        request.same_mission &&
        request.same_mission(record->identity, *record->mission->plan().trajectory);
    facts.owner = record->owner;
    facts.next_segment = record->next_segment;
  }
  const Admission admission = decide_admission(facts);
  if (admission == Admission::new_mission) return admission;
  const Clock::time_point now = now_();
  const StatusInstance instance{id, request.writer};
  if (admission == Admission::answer_again) {
    Counters::bump(counters_.registrations_answered_again);
    note_activity(stripe, id, *record, now);
    // Another writer of the owner's participant has an instance of its own.
    if (dds::same_writer(request.writer, record->owner) || keep_loose(stripe, instance, now)) {
      stripe.outbox.emplace_back(accepted_event(instance, *record));
    }
    logger(kRegistryLog)->debug("uav={}: identical registration, answered again", id);
  } else {
    reject_locked(stripe, instance, admission_reason_code(admission),
                  admission == Admission::invalid_field ? request.field_errors
                                                        : admission_reason(admission, id, facts),
                  now);
  }
  publish_outbox(stripe, std::move(lock));
  return admission;
}

void FleetStore::reject(const RegistrationRequest& request, std::uint16_t reason_code,
                        const std::string& reason) {
  Stripe& stripe = stripe_of(request.uav_id);
  std::unique_lock lock(stripe.mutex);
  reject_locked(stripe, {request.uav_id, request.writer}, reason_code, reason, now_());
  publish_outbox(stripe, std::move(lock));
}

void FleetStore::reject_locked(Stripe& stripe, const StatusInstance& instance,
                               std::uint16_t reason_code, std::string reason,
                               Clock::time_point now) {
  const auto& [uav_id, writer] = instance;
  log_.rejection(uav_id, reason_code, reason, now);
  if (reason_code < kReasonCodes) Counters::bump(counters_.rejections[reason_code]);
  const Record* record = find(stripe, uav_id);
  if (record == nullptr || !dds::same_writer(record->owner, writer)) {
    if (!keep_loose(stripe, instance, now)) return;  // withheld
  }
  stripe.outbox.emplace_back(StatusRejected{uav_id, writer, reason_code, std::move(reason)});
}

bool FleetStore::keep_loose(Stripe& stripe, const StatusInstance& instance, Clock::time_point now) {
  auto it = stripe.loose.find(instance);
  if (it == stripe.loose.end()) {
    {
      const std::lock_guard lock(participants_mutex_);
      const auto& prefix = instance.second.guidPrefix;
      const auto found = loose_by_participant_.find(prefix);
      const std::uint64_t held = found == loose_by_participant_.end() ? 0 : found->second;
      if (held >= limits_.max_loose_answers_per_participant) {
        Counters::bump(counters_.answers_withheld);
        log_.withheld(instance.first, prefix_text(instance.second), held, now);
        return false;
      }
      ++loose_by_participant_[prefix];
    }
    it = stripe.loose.emplace(instance, 0).first;
  } else {
    stripe.loose_by_generation.erase(it->second);
  }
  const std::uint64_t generation = stripe.next_generation++;
  it->second = generation;
  stripe.loose_by_generation.emplace(generation, instance);
  stripe.due.push({now + limits_.linger, instance.first, generation, Due::rejection});
  return true;
}

void FleetStore::forget_loose(Stripe& stripe,
                              std::map<StatusInstance, std::uint64_t>::iterator it) {
  {
    const std::lock_guard lock(participants_mutex_);
    const auto held = loose_by_participant_.find(it->first.second.guidPrefix);
    if (held != loose_by_participant_.end() && --held->second == 0) {
      loose_by_participant_.erase(held);
    }
  }
  stripe.loose_by_generation.erase(it->second);
  stripe.loose.erase(it);
}

void FleetStore::count_live(const Record& record, int delta) {
  if (delta > 0) {
    live_path_vertices_ += record.path_vertices;
  } else {
    live_path_vertices_ -= record.path_vertices;
  }
  const std::lock_guard lock(participants_mutex_);
  std::uint64_t& count = live_by_participant_[record.owner.guidPrefix];
  count = delta > 0 ? count + 1 : count - 1;
  if (count == 0) live_by_participant_.erase(record.owner.guidPrefix);
}

std::uint64_t FleetStore::live_of_participant(const dds::WriterGuid& writer) const {
  const std::lock_guard lock(participants_mutex_);
  const auto it = live_by_participant_.find(writer.guidPrefix);
  return it == live_by_participant_.end() ? 0 : it->second;
}

void FleetStore::admit(const RegistrationRequest& request, PreparedMission prepared) {
  const std::uint32_t uav_id = request.uav_id;
  const dds::WriterGuid& writer = request.writer;
  Stripe& stripe = stripe_of(uav_id);
  std::unique_lock lock(stripe.mutex);
  const Clock::time_point now = now_();
  const auto [it, inserted] = stripe.records.try_emplace(uav_id);
  Record& record = it->second;
  bool kpi_instance = false;
  if (!inserted) {
    // answer() found no live record, and only the registration thread makes one.
    if (is_live(record.state)) {
      throw std::logic_error("FleetStore::admit: uav_id " + std::to_string(uav_id) + " is " +
                             state_name(record.state) + ", not finished");
    }
    // The same key: the writer keeps the instance. A batched UAV's key is its batch: in
    // another batch (or none), it leaves the old one.
    const BatchKey old_batch = batch_of(record);
    kpi_instance = record.kpi_instance;
    if (kpi_instance && !(old_batch == BatchKey{request.batch_id, writer.guidPrefix})) {
      if (old_batch.batched() || request.batch_id != 0) {
        stripe.outbox.emplace_back(KpiDisposed{uav_id, old_batch});
        kpi_instance = false;
      }
    }
    // The finished record's status instance goes now (its linger entry finds it replaced).
    if (!dds::same_writer(record.owner, writer)) {
      stripe.outbox.emplace_back(StatusDisposed{uav_id, record.owner});
    }
    --state_counts_[static_cast<std::size_t>(record.state)];
  }
  record = Record{};
  ++state_counts_[static_cast<std::size_t>(UavState::registered)];
  record.state = UavState::registered;
  record.owner = writer;
  record.batch_id = request.batch_id;
  record.path_vertices = request.path_vertices;
  record.identity = prepared.identity;
  record.world = std::move(prepared.world);
  record.mission = std::move(prepared.mission);
  record.generation = stripe.next_generation++;
  record.feasible_arms = record.mission->feasible_arms();
  record.kpi_instance = kpi_instance;
  count_live(record, +1);
  note_activity(stripe, uav_id, record, now);
  // The record's own status instance is no longer loose.
  if (const auto own = stripe.loose.find({uav_id, writer}); own != stripe.loose.end()) {
    forget_loose(stripe, own);
  }
  Counters::bump(counters_.registrations_accepted);
  stripe.outbox.emplace_back(accepted_event({uav_id, writer}, record));
  const MissionPlan& plan = record.mission->plan();
  logger(kRegistryLog)
      ->debug("uav={}: registered segments={} speeds={} altitude_m={} path_m={} owner={} batch={}",
              uav_id, plan.segments, plan.speeds_mps.size(), plan.altitude_m,
              plan.trajectory->length_m(), prefix_text(writer), request.batch_id);
  const std::optional<SegmentTicket> first = take_early(stripe, uav_id, record);
  publish_outbox(stripe, std::move(lock));
  if (first) fly_kept(*first);
}

StatusAccepted FleetStore::accepted_event(const StatusInstance& instance, const Record& record) {
  const MissionPlan& plan = record.mission->plan();
  return {
      instance.first,          instance.second,        static_cast<std::uint32_t>(plan.segments),
      plan.speeds_mps.front(), plan.speeds_mps.back(), record.identity.v_step_mps};
}

void FleetStore::drop_command(const CommandRequest& command, DropReason reason,
                              const std::string& detail) {
  dropped(command, reason, [&] { return detail; });
}

DropReason FleetStore::dropped(const CommandRequest& command, DropReason reason,
                               const std::function<std::string()>& detail) {
  Counters::bump(counters_.commands_dropped[static_cast<std::size_t>(reason)]);
  log_.drop(command.uav_id, command.segment_index, command.speed_mps, reason, command.received,
            detail);
  return reason;
}

FleetStore::CommandOutcome FleetStore::accept_command(const CommandRequest& command) {
  if (!accepting_.load()) {
    return dropped(command, DropReason::shutting_down,
                   [] { return "the service is shutting down"; });
  }
  Stripe& stripe = stripe_of(command.uav_id);
  std::unique_lock lock(stripe.mutex);
  Record* record = find(stripe, command.uav_id);
  if (record == nullptr) {
    // A per-UAV command may come before its registration is admitted: a restarted service
    // receives both histories at once, on two topics.
    if (!command.batch_id && limits_.keep_early_commands) {
      return keep_early(stripe, command, now_());
    }
    return dropped(command, DropReason::unknown, [] { return "no such UAV"; });
  }
  if (!dds::same_participant(command.writer, record->owner)) {
    return dropped(command, DropReason::wrong_writer, [&] {
      return "writer " + dds::to_string(command.writer) +
             " is not of the registering participant " + prefix_text(record->owner);
    });
  }
  // A batch entry is for a UAV of that batch (the participant is checked above); the per-UAV
  // topic serves every UAV.
  if (command.batch_id && *command.batch_id != record->batch_id) {
    return dropped(command, DropReason::wrong_batch, [&] {
      return record->batch_id == 0 ? std::string("the UAV uses the per-UAV topics")
                                   : fmt::format("the UAV is in batch {}", record->batch_id);
    });
  }
  if (!is_live(record->state)) {
    return dropped(command, DropReason::done,
                   [&] { return std::string("the UAV is ") + state_name(record->state); });
  }
  CommandOutcome outcome = decide_command(stripe, command.uav_id, *record, command, false);
  publish_outbox(stripe, std::move(lock));  // a resume conflict's status
  return outcome;
}

FleetStore::CommandOutcome FleetStore::decide_command(Stripe& stripe, std::uint32_t uav_id,
                                                      Record& record, const CommandRequest& command,
                                                      bool from_history) {
  // Kept commands are per-UAV ones of per-UAV flights: the batched protocol flies a UAV
  // again from segment 0 after a restart (docs/dds.md).
  const bool resumable = !command.batch_id && record.batch_id == 0;
  const std::uint32_t segment = command.segment_index;
  const std::size_t segments = record.mission->plan().segments;
  // One segment in flight per UAV; the owner's commands for later ones wait their turn.
  if (record.busy) {
    if (resumable && segment > record.next_segment && segment < segments) {
      return keep_ahead(record, command);
    }
    return dropped(command, DropReason::wrong_segment,
                   [&] { return fmt::format("segment {} is in flight", record.next_segment); });
  }
  if (segment != record.next_segment) {
    if (resumable && (segment >= segments || (record.next_segment == 0 && segment > 0))) {
      resume_conflict(
          stripe, uav_id, record,
          segment >= segments
              ? fmt::format("a command for segment {}, past the mission's {} segments", segment,
                            segments)
              : fmt::format("the flight's first command is for segment {}: the commands of "
                            "segments 0 to {} never came (the agent's speed_command writer "
                            "keeps fewer than the mission's {} segments)",
                            segment, segment - 1, segments),
          now_());
      return DropReason::wrong_segment;
    }
    return dropped(command, DropReason::wrong_segment,
                   [&] { return fmt::format("expected seg={}", record.next_segment); });
  }
  auto arm = arm_for(record, command.speed_mps);
  if (auto* why = std::get_if<std::string>(&arm)) {
    if (from_history) {
      resume_conflict(stripe, uav_id, record,
                      fmt::format("the kept command of segment {} asks for {} m/s: {}", segment,
                                  command.speed_mps, *why),
                      now_());
      return DropReason::bad_speed;
    }
    return dropped(command, DropReason::bad_speed, [&] { return *why; });
  }
  if (from_history) Counters::bump(counters_.commands_replayed);
  return make_ticket(record, command, std::get<std::size_t>(arm), from_history);
}

std::variant<std::size_t, std::string> FleetStore::arm_for(const Record& record,
                                                           double speed_mps) const {
  const std::vector<double>& speeds = record.mission->plan().speeds_mps;
  const std::optional<std::size_t> arm = dds::arm_of_speed(speeds, speed_mps);
  const auto& feasible = record.feasible_arms;
  if (arm && std::binary_search(feasible.begin(), feasible.end(), *arm)) return *arm;
  const dds::NextSpeedRange range = dds::next_speed_range(speeds, feasible);
  return fmt::format("{}; feasible [{}, {}] m/s",
                     arm ? "a speed of the set, not reachable under a_max"
                         : "not a speed of the set (within 1e-9)",
                     range.v_lo_mps, range.v_hi_mps);
}

SegmentTicket FleetStore::make_ticket(Record& record, const CommandRequest& command,
                                      std::size_t arm, bool kept) {
  record.busy = true;
  ++busy_count_;
  Counters::bump(counters_.commands_accepted);
  SegmentTicket ticket;
  ticket.uav_id = command.uav_id;
  ticket.segment_index = command.segment_index;
  ticket.arm = arm;
  ticket.received = command.received;
  ticket.owner = record.owner;
  ticket.batch = batch_of(record);
  ticket.generation = record.generation;
  ticket.mission = record.mission;
  ticket.world = record.world;
  ticket.kept = kept;
  ticket.written_s = command.written_s;
  return ticket;
}

bool FleetStore::next_command_kept(const SegmentTicket& ticket) const {
  const Stripe& stripe = stripe_of(ticket.uav_id);
  const std::lock_guard lock(stripe.mutex);
  const auto it = stripe.records.find(ticket.uav_id);
  if (it == stripe.records.end() || it->second.generation != ticket.generation) return false;
  const auto& ahead = it->second.ahead;
  return !ahead.empty() && ahead.front().segment_index == ticket.segment_index + 1;
}

FleetStore::CommandOutcome FleetStore::keep_ahead(Record& record, const CommandRequest& command) {
  auto& ahead = record.ahead;
  const auto at = std::lower_bound(ahead.begin(), ahead.end(), command.segment_index,
                                   [](const CommandRequest& kept, std::uint32_t segment) {
                                     return kept.segment_index < segment;
                                   });
  if (at != ahead.end() && at->segment_index == command.segment_index) {
    return dropped(command, DropReason::wrong_segment, [&] {
      return fmt::format("a command for segment {} is kept already", command.segment_index);
    });
  }
  if (ahead.size() >= limits_.max_commands_ahead) {
    return dropped(command, DropReason::wrong_segment, [&] {
      return fmt::format("{} commands are kept for later segments already", ahead.size());
    });
  }
  ahead.insert(at, command);
  return CommandKept{};
}

FleetStore::CommandOutcome FleetStore::keep_early(Stripe& stripe, const CommandRequest& command,
                                                  Clock::time_point now) {
  if (early_count_.load() >= limits_.max_early_commands) {
    return dropped(command, DropReason::unknown, [&] {
      return fmt::format("no such UAV ({} commands wait for their registration already)",
                         limits_.max_early_commands);
    });
  }
  const auto [it, inserted] = stripe.early.try_emplace(command.uav_id);
  Early& early = it->second;
  if (early.commands.size() >= limits_.max_commands_ahead) {
    return dropped(command, DropReason::unknown, [&] {
      return fmt::format("no such UAV ({} of its commands wait for its registration already)",
                         early.commands.size());
    });
  }
  if (inserted) {
    early.generation = stripe.next_generation++;
    stripe.due.push({now + limits_.early_hold, command.uav_id, early.generation, Due::early});
  }
  early.commands.push_back(command);
  ++early_count_;
  return CommandKept{};
}

std::optional<SegmentTicket> FleetStore::take_early(Stripe& stripe, std::uint32_t uav_id,
                                                    Record& record) {
  const auto it = stripe.early.find(uav_id);
  if (it == stripe.early.end()) return std::nullopt;
  const std::vector<CommandRequest> commands = std::move(it->second.commands);
  stripe.early.erase(it);
  early_count_ -= commands.size();
  std::optional<SegmentTicket> ticket;
  for (const CommandRequest& command : commands) {
    if (!is_live(record.state)) {
      dropped(command, DropReason::done,
              [&] { return std::string("the UAV is ") + state_name(record.state); });
    } else if (!dds::same_participant(command.writer, record.owner)) {
      dropped(command, DropReason::wrong_writer, [&] {
        return "writer " + dds::to_string(command.writer) +
               " is not of the registering participant " + prefix_text(record.owner);
      });
    } else if (auto outcome = decide_command(stripe, uav_id, record, command, true);
               std::holds_alternative<SegmentTicket>(outcome)) {
      ticket = std::get<SegmentTicket>(std::move(outcome));
    }
  }
  return ticket;
}

void FleetStore::drop_early(Stripe& stripe, std::uint32_t uav_id, const char* why) {
  const auto it = stripe.early.find(uav_id);
  if (it == stripe.early.end()) return;
  early_count_ -= it->second.commands.size();
  for (const CommandRequest& command : it->second.commands) {
    dropped(command, DropReason::unknown, [&] { return std::string(why); });
  }
  stripe.early.erase(it);
}

std::optional<SegmentTicket> FleetStore::ticket_from_ahead(Stripe& stripe, std::uint32_t uav_id,
                                                           Record& record) {
  const CommandRequest command = std::move(record.ahead.front());
  record.ahead.erase(record.ahead.begin());
  if (command.segment_index != record.next_segment) {
    // Commands of one writer come in order: a hole here is not a history, but a command
    // written ahead of its KPI. It and the later ones are dropped.
    dropped(command, DropReason::wrong_segment,
            [&] { return fmt::format("expected seg={}", record.next_segment); });
    for (const CommandRequest& later : record.ahead) {
      dropped(later, DropReason::wrong_segment,
              [&] { return fmt::format("expected seg={}", record.next_segment); });
    }
    record.ahead.clear();
    return std::nullopt;
  }
  auto outcome = decide_command(stripe, uav_id, record, command, true);
  if (auto* ticket = std::get_if<SegmentTicket>(&outcome)) return std::move(*ticket);
  return std::nullopt;
}

void FleetStore::resume_conflict(Stripe& stripe, std::uint32_t uav_id, Record& record,
                                 const std::string& why, Clock::time_point now) {
  std::string reason = fmt::format("{}; segments flown: {} of {}", why, record.next_segment,
                                   record.mission->plan().segments);
  logger(kRegistryLog)->warn("uav={}: the command history cannot be flown: {}", uav_id, reason);
  for (const CommandRequest& kept : record.ahead) {
    dropped(kept, DropReason::wrong_segment, [] { return "the flight ended"; });
  }
  record.ahead.clear();
  finish(stripe, uav_id, record, UavState::failed, now);
  Counters::bump(counters_.rejections[msg::REASON_RESUME_CONFLICT]);
  stripe.outbox.emplace_back(
      StatusRejected{uav_id, record.owner, msg::REASON_RESUME_CONFLICT, std::move(reason)});
}

bool FleetStore::complete_segment(const SegmentTicket& ticket, FlownSegment flown) {
  const std::uint32_t id = ticket.uav_id;
  Stripe& stripe = stripe_of(id);
  std::unique_lock lock(stripe.mutex);
  Record* record = find_ticket(stripe, ticket);
  if (record == nullptr) return false;
  const Clock::time_point now = now_();
  record->busy = false;
  --busy_count_;
  record->next_segment = flown.segment.index + 1;
  record->feasible_arms = std::move(flown.next_feasible_arms);
  if (flown.segment.done) {
    finish(stripe, id, *record, UavState::done, now);
  } else if (record->state == UavState::registered) {
    set_state(*record, UavState::flying);
  }
  // The owner's command for the next segment is here already: the agent had this KPI (it
  // answers a KPI with the next command), so the KPI is not written again; the next segment
  // flies at once. This is how a restarted service goes through a flight's history.
  std::optional<SegmentTicket> kept;
  if (is_live(record->state) && !record->ahead.empty()) {
    kept = ticket_from_ahead(stripe, id, *record);
  }
  note_activity(stripe, id, *record, now);
  if (kept) {
    Counters::bump(counters_.kpis_superseded);
    publish_outbox(stripe, std::move(lock));
    fly_kept(*kept);
    return true;
  }
  const MissionPlan& plan = record->mission->plan();
  const dds::NextSpeedRange next = dds::next_speed_range(plan.speeds_mps, record->feasible_arms);
  const bool joins_batch = !record->kpi_instance;
  record->kpi_instance = true;
  // The record has moved on before the write: the agent's next command may arrive before
  // write() returns.
  stripe.outbox.emplace_back(SegmentKpi{id, std::move(flown.segment), plan.altitude_m,
                                        next.v_lo_mps, next.v_hi_mps, batch_of(*record),
                                        joins_batch});
  if (keep_last_kpi_) {
    record->last_kpi = std::make_unique<SegmentKpi>(std::get<SegmentKpi>(stripe.outbox.back()));
    record->reassert_kpi = false;
  }
  publish_outbox(stripe, std::move(lock));
  return true;
}

void FleetStore::fail_segment(const SegmentTicket& ticket, const std::string& error) {
  Stripe& stripe = stripe_of(ticket.uav_id);
  std::unique_lock lock(stripe.mutex);
  Record* record = find_ticket(stripe, ticket);
  if (record == nullptr) return;
  record->busy = false;
  --busy_count_;
  finish(stripe, ticket.uav_id, *record, UavState::failed, now_());
  if (ticket.batch.batched())
    stripe.outbox.emplace_back(BatchKpiSkipped{ticket.uav_id, ticket.batch});
  logger(kRegistryLog)
      ->error("uav={} seg={}: failed: {}", ticket.uav_id, ticket.segment_index, error);
  Counters::bump(counters_.rejections[msg::REASON_INTERNAL_ERROR]);
  stripe.outbox.emplace_back(
      StatusRejected{ticket.uav_id, record->owner, msg::REASON_INTERNAL_ERROR,
                     fmt::format("segment {} failed: {}", ticket.segment_index, error)});
  publish_outbox(stripe, std::move(lock));
}

void FleetStore::note_activity(Stripe& stripe, std::uint32_t uav_id, Record& record,
                               Clock::time_point now) {
  record.last_activity = now;
  // One silence entry per live record at most: when it comes due early (the UAV was active
  // since), expire_due pushes it again at last_activity + deadline. No push per segment.
  if (record.silence_queued || !is_live(record.state) || record.busy) return;
  record.silence_queued = true;
  stripe.due.push({now + limits_.command_deadline, uav_id, record.generation, Due::silence});
}

void FleetStore::set_state(Record& record, UavState state) {
  // The new state first: live_count() never undercounts (capacity errs on the safe side).
  ++state_counts_[static_cast<std::size_t>(state)];
  --state_counts_[static_cast<std::size_t>(record.state)];
  record.state = state;
}

void FleetStore::finish(Stripe& stripe, std::uint32_t uav_id, Record& record, UavState state,
                        Clock::time_point now) {
  count_live(record, -1);
  set_state(record, state);
  stripe.due.push({now + limits_.linger, uav_id, record.generation, Due::linger});
  if (state == UavState::done) ++missions_done_;
  if (state == UavState::expired) ++missions_expired_;
  if (state == UavState::failed) ++missions_failed_;
  logger(kRegistryLog)->debug("uav={}: {}", uav_id, state_name(state));
}

void FleetStore::expire(Stripe& stripe, std::uint32_t uav_id, Record& record,
                        Clock::time_point now) {
  const double silent_s = seconds_of(now - record.last_activity);
  finish(stripe, uav_id, record, UavState::expired, now);
  Counters::bump(counters_.rejections[msg::REASON_EXPIRED]);
  stripe.outbox.emplace_back(StatusRejected{
      uav_id, record.owner, msg::REASON_EXPIRED,
      fmt::format("no valid command for segment {} within {} s (service.command_deadline_s)",
                  record.next_segment, seconds_of(limits_.command_deadline))});
  // No KPI is due any more; the status instance stays for the linger time so that a live but
  // slow agent still reads REASON_EXPIRED.
  if (record.kpi_instance) stripe.outbox.emplace_back(KpiDisposed{uav_id, batch_of(record)});
  record.kpi_instance = false;
  logger(kRegistryLog)
      ->info("uav={} seg={}: expired after {:.3f} s of silence", uav_id, record.next_segment,
             silent_s);
}

bool FleetStore::handle_due(Stripe& stripe, const ExpiryQueue<Due>::Entry& entry,
                            Clock::time_point now) {
  const std::uint32_t id = entry.uav_id;
  if (entry.kind == Due::early) {
    const auto it = stripe.early.find(id);
    if (it == stripe.early.end() || it->second.generation != entry.generation) return false;
    // A registration still waiting to be handled may be this uav_id's.
    if (registrations_pending_ != nullptr && registrations_pending_->load() > 0) {
      stripe.due.push({now + limits_.early_hold, id, entry.generation, Due::early});
      return false;
    }
    drop_early(stripe, id, "no such UAV: no registration of it came");
    return true;  // drop counts changed
  }
  if (entry.kind == Due::rejection) {
    const auto it = stripe.loose_by_generation.find(entry.generation);
    if (it == stripe.loose_by_generation.end()) return false;  // answered again, or admitted
    const StatusInstance instance = it->second;
    forget_loose(stripe, stripe.loose.find(instance));
    stripe.outbox.emplace_back(StatusDisposed{instance.first, instance.second});
    return false;
  }
  Record* record = find(stripe, id);
  if (record == nullptr || record->generation != entry.generation) return false;  // replaced
  if (entry.kind == Due::silence) {
    record->silence_queued = false;
    // A finished UAV does not expire; a busy one queues again when its segment completes.
    if (!is_live(record->state) || record->busy) return false;
    const Clock::time_point deadline = record->last_activity + limits_.command_deadline;
    if (deadline > now) {  // active since the entry was pushed
      record->silence_queued = true;
      stripe.due.push({deadline, id, record->generation, Due::silence});
      return false;
    }
    expire(stripe, id, *record, now);
    return true;
  }
  if (is_live(record->state)) return false;  // cannot happen: a record lingers once finished
  if (record->kpi_instance) stripe.outbox.emplace_back(KpiDisposed{id, batch_of(*record)});
  stripe.outbox.emplace_back(StatusDisposed{id, record->owner});
  --state_counts_[static_cast<std::size_t>(record->state)];
  logger(kRegistryLog)->debug("uav={}: {} instances disposed", id, state_name(record->state));
  stripe.records.erase(id);
  return true;
}

void FleetStore::expire_due(Clock::time_point now) {
  bool changed = false;
  for (Stripe& stripe : stripes_) {
    std::unique_lock lock(stripe.mutex);
    while (const auto entry = stripe.due.pop_due(now)) {
      changed = handle_due(stripe, *entry, now) || changed;
    }
    publish_outbox(stripe, std::move(lock));
  }
  if (changed) changes_.notify();
}

bool FleetStore::wait_idle(Clock::time_point deadline) const {
  for (;;) {
    const std::uint64_t seen = changes_.generation();
    if (busy_count_.load() == 0) return true;
    if (!changes_.wait_change(seen, deadline)) return busy_count_.load() == 0;
  }
}

std::size_t FleetStore::reassert_statuses() {
  std::size_t flights = 0;
  for (Stripe& stripe : stripes_) {
    std::unique_lock lock(stripe.mutex);
    for (auto& [id, record] : stripe.records) {
      if (!is_live(record.state)) continue;
      ++flights;
      stripe.outbox.emplace_back(accepted_event({id, record.owner}, record));
      record.reassert_kpi = !record.busy && record.last_kpi != nullptr;
    }
    publish_outbox(stripe, std::move(lock));
  }
  changes_.notify();
  return flights;
}

std::size_t FleetStore::reassert_kpis(const std::function<bool(const dds::WriterGuid&)>& ready) {
  std::size_t left = 0;
  for (Stripe& stripe : stripes_) {
    std::unique_lock lock(stripe.mutex);
    for (auto& [id, record] : stripe.records) {
      if (!record.reassert_kpi) continue;
      if (!is_live(record.state) || record.busy) {  // moved on since: its next KPI will come
        record.reassert_kpi = false;
      } else if (ready(record.owner)) {
        record.reassert_kpi = false;
        stripe.outbox.emplace_back(*record.last_kpi);
      } else {
        ++left;
      }
    }
    publish_outbox(stripe, std::move(lock));
  }
  return left;
}

void FleetStore::dispose_all() {
  for (Stripe& stripe : stripes_) {
    std::unique_lock lock(stripe.mutex);
    for (const auto& [id, record] : stripe.records) {
      if (record.kpi_instance) stripe.outbox.emplace_back(KpiDisposed{id, batch_of(record)});
      stripe.outbox.emplace_back(StatusDisposed{id, record.owner});
      if (is_live(record.state)) count_live(record, -1);
      --state_counts_[static_cast<std::size_t>(record.state)];
      if (record.busy) --busy_count_;
    }
    while (!stripe.loose.empty()) {
      const StatusInstance instance = stripe.loose.begin()->first;
      forget_loose(stripe, stripe.loose.begin());
      stripe.outbox.emplace_back(StatusDisposed{instance.first, instance.second});
    }
    stripe.records.clear();
    for (const auto& [id, early] : stripe.early) early_count_ -= early.commands.size();
    stripe.early.clear();
    stripe.due.clear();
    publish_outbox(stripe, std::move(lock));
  }
  changes_.notify();
}

void FleetStore::fill(ServiceStats& stats) const {
  for (std::size_t s = 0; s < kUavStates; ++s) stats.uavs[s] = state_counts_[s].load();
  stats.missions_done = missions_done_.load();
  stats.missions_expired = missions_expired_.load();
  stats.missions_failed = missions_failed_.load();
}

std::optional<UavState> FleetStore::state_of(std::uint32_t uav_id) const {
  const Stripe& stripe = stripe_of(uav_id);
  const std::lock_guard lock(stripe.mutex);
  const auto it = stripe.records.find(uav_id);
  if (it == stripe.records.end()) return std::nullopt;
  return it->second.state;
}

}  // namespace skylink::netsvc
