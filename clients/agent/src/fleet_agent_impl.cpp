// FleetAgent::Impl: building the entities, and everything that happens per sample: one
// UAV's step under its lock, then its DDS writes.
#include "fleet_agent_impl.hpp"

#include <fastdds/rtps/common/InstanceHandle.h>
#include <spdlog/fmt/fmt.h>

#include "skylink/agent/agent_logger.hpp"
#include "skylink/agent/dds_translation.hpp"
#include "skylink/agent/uav_filter.hpp"
#include "skylink/agent/uav_ids.hpp"
#include "skylink/dds/return_code.hpp"
#include "skylink/dds/status_translation.hpp"
#include "skylink/dds/take_all.hpp"
#include "skylink/dds/topic_traits.hpp"
#include "skylink/dds/writer_identity.hpp"

namespace skylink::agent {

namespace {

// A status written more than this before the agent registered its UAV belongs to an earlier
// flight of the same uav_id (the service keeps statuses TRANSIENT_LOCAL). The margin covers
// clock offsets between hosts.
constexpr double kStaleStatusMargin_s = 1.0;

// KPIs from another participant than the flight's service, held per UAV (Slot::held_kpis): in
// lock-step one is due at a time; the bound keeps a flood of forged ones small.
constexpr std::size_t kMaxHeldKpis = 8;

double seconds_of(const rtps::Time_t& t) {
  return static_cast<double>(t.seconds()) + static_cast<double>(t.nanosec()) * 1e-9;
}

}  // namespace

double now_source_s() {
  rtps::Time_t t;
  rtps::Time_t::now(t);
  return seconds_of(t);
}

FleetAgent::Impl::Impl(const AgentProfile& p, FleetConfig c) : profile(p), config(std::move(c)) {
  if (config.uav_ids.empty()) throw std::invalid_argument("FleetAgent: no UAVs");
  const std::uint32_t first = config.uav_ids.front();
  (void)make_registration(profile, first, config.seed_base);  // InputError before any DDS
  slots.reserve(config.uav_ids.size());
  for (const std::uint32_t id : config.uav_ids) {
    slots.push_back(std::make_unique<Slot>(id, rd_seed_for(id, first, config.seed_base), profile));
    Slot* slot = slots.back().get();
    by_id.emplace(id, slot);
  }

  participant = std::make_unique<dds::Participant>(config.participant);
  const UavFilter filter = make_uav_filter(config.uav_ids);
  if (!filter.exact) {
    agent_logger()->info(
        "uavs={}: more id runs than filter parameters; filtering [{}, {}] and "
        "dropping the ids in between",
        format_uav_ids(config.uav_ids), config.uav_ids.front(), config.uav_ids.back());
  }
  // The registration writer first: the status filter names it.
  dds::WriterOptions registration_options;
  registration_options.listener = &registration_listener;
  registration_options.mask = fdds::StatusMask::publication_matched();
  registration_writer =
      &participant->create_writer(dds::TopicId::registration, registration_options);
  registration_writer_guid = registration_writer->guid();
  const UavFilter status_filter =
      make_status_filter(config.uav_ids, dds::to_octets(registration_writer_guid));
  auto& status_topic = participant->create_filtered_topic(
      dds::TopicId::registration_status, std::string(dds::kRegistrationStatusTopic) + "/agent",
      status_filter.expression, status_filter.parameters, status_filter.filter_class);
  own_prefix = participant->domain_participant().guid().guidPrefix;

  dds::ReaderOptions status_options;
  status_options.listener = &status_listener;
  status_options.filtered_topic = &status_topic;
  status_reader = &participant->create_reader(dds::TopicId::registration_status, status_options);

  if (config.batch_id != 0) {
    create_batch_endpoints();
    return;
  }
  auto& kpi_topic = participant->create_filtered_topic(
      dds::TopicId::link_kpi, std::string(dds::kLinkKpiTopic) + "/agent", filter.expression,
      filter.parameters, filter.filter_class);
  dds::ReaderOptions kpi_options;
  kpi_options.listener = &kpi_listener;
  kpi_options.filtered_topic = &kpi_topic;
  kpi_reader = &participant->create_reader(dds::TopicId::link_kpi, kpi_options);

  dds::WriterOptions command_options;
  command_options.listener = &command_listener;
  command_options.mask = fdds::StatusMask::publication_matched();
  command_writer = &participant->create_writer(dds::TopicId::speed_command, command_options);
  agent_logger()->debug("uavs={}: filter \"{}\"", format_uav_ids(config.uav_ids),
                        filter.expression);
}

// The batch reader selects the batch_id with the uav_id filter class (a batch type's first
// member is its batch_id); the owner prefix is checked on each sample (take_kpi_batches).
// The command batch writer's matches tell which participants read our commands, as the
// per-UAV command writer's do.
void FleetAgent::Impl::create_batch_endpoints() {
  const std::string id = std::to_string(config.batch_id);
  auto& batch_topic = participant->create_filtered_topic(
      dds::TopicId::link_kpi_batch, std::string(dds::kLinkKpiBatchTopic) + "/agent",
      dds::kUavIdFilterExpression, {id}, dds::kUavIdFilterClass);
  dds::ReaderOptions batch_options;
  batch_options.listener = &kpi_batch_listener;
  batch_options.filtered_topic = &batch_topic;
  kpi_batch_reader = &participant->create_reader(dds::TopicId::link_kpi_batch, batch_options);

  dds::WriterOptions command_options;
  command_options.listener = &command_listener;
  command_options.mask = fdds::StatusMask::publication_matched();
  command_batch_writer =
      &participant->create_writer(dds::TopicId::speed_command_batch, command_options);
  agent_logger()->debug("uavs={}: batched delivery, batch_id={}", format_uav_ids(config.uav_ids),
                        config.batch_id);
}

void FleetAgent::Impl::complete(Slot& slot, const Pending& pending,
                                std::vector<msg::SpeedCommand>* gathered) {
  const std::uint32_t uav = slot.agent.uav_id();
  if (pending.command) {
    msg::SpeedCommand command = to_command(uav, *pending.command);
    if (config.on_loop) {
      const std::lock_guard lock(slot.mutex);
      slot.command_segment = command.segment_index();
      slot.command_written = Clock::now();
    }
    if (gathered != nullptr) {
      gathered->push_back(std::move(command));
    } else {
      outbox.post(std::move(command));
    }
  }
  if (pending.dispose) {
    msg::Registration key;
    key.uav_id(uav);
    const ReturnCode rc = registration_writer->dispose(&key, fdds::HANDLE_NIL);
    if (rc != ReturnCode::RETCODE_OK) {
      agent_logger()->warn("uav={}: disposing the registration: {}", uav,
                           dds::return_code_name(rc));
    }
  }
  if (pending.ended) {
    ++terminal;
    notify();
  }
}

// In the outbox's sender thread. A failed write fails the UAV.
void FleetAgent::Impl::write_command(const msg::SpeedCommand& command) {
  // write() takes a non-const pointer but only reads the sample.
  const ReturnCode rc =
      command_writer->write(const_cast<msg::SpeedCommand*>(&command), fdds::HANDLE_NIL);
  if (rc == ReturnCode::RETCODE_OK) {
    ++commands;
    return;
  }
  Slot* slot = find(command.uav_id());
  if (slot == nullptr) return;
  with_slot(*slot, [&](Pending&) {
    slot->agent.fail(FailureKind::internal, "writing the SpeedCommand of segment " +
                                                std::to_string(command.segment_index()) + ": " +
                                                dds::return_code_name(rc));
  });
}

// In the outbox's sender thread: everything queued, in samples of at most MAX_BATCH_UAVS.
// A failed write fails the UAVs of that sample.
void FleetAgent::Impl::write_command_batches(const std::vector<msg::SpeedCommand>& queued) {
  for (std::size_t first = 0; first < queued.size(); first += msg::MAX_BATCH_UAVS) {
    const std::size_t last = std::min<std::size_t>(queued.size(), first + msg::MAX_BATCH_UAVS);
    msg::SpeedCommandBatch sample;
    sample.batch_id(config.batch_id);
    sample.round(++command_round);
    sample.commands().assign(queued.begin() + static_cast<std::ptrdiff_t>(first),
                             queued.begin() + static_cast<std::ptrdiff_t>(last));
    const ReturnCode rc = command_batch_writer->write(&sample, fdds::HANDLE_NIL);
    if (rc == ReturnCode::RETCODE_OK) {
      ++command_batches;
      commands += last - first;
      continue;
    }
    for (std::size_t i = first; i < last; ++i) {
      Slot* slot = find(queued[i].uav_id());
      if (slot == nullptr) continue;
      with_slot(*slot, [&](Pending&) {
        slot->agent.fail(FailureKind::internal, "writing the SpeedCommandBatch of segment " +
                                                    std::to_string(queued[i].segment_index()) +
                                                    ": " + dds::return_code_name(rc));
      });
    }
  }
}

// --- the listeners ------------------------------------------------------------------------

void FleetAgent::Impl::take_kpis(fdds::DataReader& reader) {
  dds::take_all<msg::LinkKpi>(reader,
                              [&](const msg::LinkKpi& sample, const fdds::SampleInfo& info) {
                                if (stopping) return;
                                // Disposals carry no data and tell nothing: an expiry comes as an
                                // EXPIRED status, which is data (a DDS-SQL filtered reader never
                                // even gets disposes; the uav_id class passes them).
                                if (!info.valid_data) return;
                                handle_kpi(sample, dds::writer_guid(info), nullptr);
                              });
}

void FleetAgent::Impl::take_kpi_batches(fdds::DataReader& reader) {
  std::vector<msg::SpeedCommand> gathered;
  dds::take_all<msg::LinkKpiBatch>(
      reader, [&](const msg::LinkKpiBatch& sample, const fdds::SampleInfo& info) {
        if (stopping || !info.valid_data) return;  // a disposed batch tells nothing (take_kpis)
        // The filter passes every batch of our batch_id; only our participant's is ours.
        if (!std::equal(sample.owner_prefix().begin(), sample.owner_prefix().end(),
                        std::begin(own_prefix.value)) ||
            sample.batch_id() != config.batch_id) {
          ++kpi_batches_foreign;
          return;
        }
        ++kpi_batches;
        const dds::WriterGuid writer = dds::writer_guid(info);
        for (const msg::LinkKpi& kpi : sample.kpis()) handle_kpi(kpi, writer, &gathered);
      });
  outbox.post_all(std::move(gathered));
}

void FleetAgent::Impl::handle_kpi(const msg::LinkKpi& sample, const dds::WriterGuid& writer,
                                  std::vector<msg::SpeedCommand>* gathered) {
  ++kpi_samples;
  Slot* slot = find(sample.uav_id());
  if (slot == nullptr) {
    ++kpi_foreign;
    return;
  }
  with_slot(
      *slot,
      [&](Pending& pending) {
        // Only the service that accepted the flight speaks for it: a KPI from any other
        // participant (a forged one) is not acted on and does not count as heard. It is held
        // (a few per UAV): if that participant's acceptance is taken later (a restarted
        // service), it is acted on then.
        if (slot->accepted_once && !dds::same_participant(writer, slot->status_writer)) {
          ++kpi_impostor;
          if (slot->held_kpis.size() < kMaxHeldKpis) {
            slot->held_kpis.emplace_back(writer, sample);
            ++kpis_held_for_resume;
          }
          return;
        }
        slot->held_kpis.clear();  // its service speaks: no takeover is under way
        act_on_kpi(*slot, sample, pending);
      },
      gathered);
}

void FleetAgent::Impl::act_on_kpi(Slot& slot, const msg::LinkKpi& sample, Pending& pending) {
  const Clock::time_point now = Clock::now();
  slot.last_heard = now;
  if (config.on_loop && slot.command_written != Clock::time_point{} &&
      slot.command_segment == sample.segment_index()) {
    config.on_loop(sample, now - slot.command_written);
    slot.command_written = Clock::time_point{};
  }
  UavAgent& agent = slot.agent;
  const std::size_t before = agent.segments_done();
  const KpiOutcome outcome = agent.on_kpi(sample);
  if (agent.segments_done() > before) {
    const double gap_s = std::chrono::duration<double>(now - slot.last_kpi_at).count();
    if (gap_s > slot.longest_kpi_gap_s) {
      slot.longest_kpi_gap_s = gap_s;
      slot.longest_gap_segment = sample.segment_index();
    }
    slot.last_kpi_at = now;
  }
  switch (outcome) {
    case KpiOutcome::command:
      pending.command = agent.next_command();
      break;
    case KpiOutcome::done: {
      const MissionSummary& s = agent.run().summary;
      agent_logger()->debug("uav={}: done segments={} T_tr={:.1f} s P={:.1f} W T_D={:.1f} s HO={}",
                            agent.uav_id(), s.segments, s.travel_time_s, s.mean_power_W,
                            s.disconnected_s, s.handovers);
      break;
    }
    case KpiOutcome::ignored:
      ++kpi_ignored;
      break;
    case KpiOutcome::failed:
      break;
  }
}

void FleetAgent::Impl::take_statuses(fdds::DataReader& reader) {
  dds::take_all<msg::RegistrationStatus>(
      reader, [&](const msg::RegistrationStatus& sample, const fdds::SampleInfo& info) {
        if (stopping) return;
        if (!info.valid_data) return;  // see take_kpis
        if (dds::is_writer_heard(sample)) {
          on_hello(sample, info);
          return;
        }
        ++status_samples;
        Slot* slot = find(sample.uav_id());
        if (slot == nullptr) {
          ++status_foreign;
          return;
        }
        with_slot(*slot, [&](Pending& pending) { handle_status(*slot, sample, info, pending); });
      });
}

void FleetAgent::Impl::handle_status(Slot& slot, const msg::RegistrationStatus& status,
                                     const fdds::SampleInfo& info, Pending& pending) {
  UavAgent& agent = slot.agent;
  if (is_terminal(agent.state())) return;
  // Each status instance answers one registration writer (status.idl): the answers to other
  // participants' registrations of this uav_id are theirs, whatever they say.
  if (!dds::same_writer(dds::registration_writer_of(status), registration_writer_guid)) {
    ++status_not_ours;
    return;
  }
  const double written_at_s = seconds_of(info.source_timestamp);
  const dds::WriterGuid writer = dds::writer_guid(info);

  if (agent.state() == UavState::waiting) {
    if (written_at_s < slot.registered_at_s - kStaleStatusMargin_s) {
      ++status_stale;  // an answer to an earlier flight of this uav_id
      return;
    }
    // A flight that was never accepted cannot have expired: only an impostor says so.
    if (!status.accepted() && status.reason_code() == msg::REASON_EXPIRED) {
      ++status_impostor;
      return;
    }
    // The first answer counts only from a service: a participant that also reads our
    // commands. Until its command reader matches ours, the answer is held.
    if (!service_reader_matched(writer)) {
      if (!slot.held_answer) ++held_answers;
      slot.held_answer = HeldStatus{status, writer, written_at_s};
      return;
    }
    answer_waiting(slot, status, writer, written_at_s, pending);
    return;
  }

  // Registered or flying.
  const bool from_our_service = dds::same_participant(writer, slot.status_writer);
  if (!status.accepted()) {
    // EXPIRED, or the service withdrew the UAV: only the service flying it can say so.
    if (!from_our_service) {
      ++status_impostor;
      agent_logger()->warn(
          "uav={}: ignoring a rejection (code={}) from {}, not from the service "
          "that accepted the flight ({})",
          agent.uav_id(), status.reason_code(), dds::to_string(writer),
          dds::to_string(slot.status_writer));
      return;
    }
    slot.last_heard = Clock::now();
    agent.on_status(status);
    return;
  }
  if (from_our_service) {
    slot.last_heard = Clock::now();
    if (written_at_s <= slot.last_status_at_s) return;  // acted on already, delivered again
    // A newer acceptance from the same service: it let the UAV go and took the registration
    // again, and waits for segment 0; the flight starts over.
    restart_flight(slot, status, writer, written_at_s, pending);
    return;
  }
  // An acceptance from another service: a restarted one (it gets the registration
  // TRANSIENT_LOCAL and waits for segment 0), or an impostor. While the service that accepted
  // the flight still has its status writer matched, it is alive and flying the UAV: the other
  // acceptance is held, and acted on only once that writer is gone (flush_held_restarts).
  if (status_writer_matched(slot.status_writer)) {
    if (!slot.held_restart) {
      ++held_restarts;
      ++restarts_held;
    }
    slot.held_restart = HeldStatus{status, writer, written_at_s};
    notify();
    return;
  }
  slot.last_heard = Clock::now();
  restart_flight(slot, status, writer, written_at_s, pending);
}

void FleetAgent::Impl::answer_waiting(Slot& slot, const msg::RegistrationStatus& status,
                                      const dds::WriterGuid& writer, double written_at_s,
                                      Pending& pending) {
  if (slot.held_answer) {
    slot.held_answer.reset();
    --held_answers;
  }
  slot.last_heard = Clock::now();
  if (slot.agent.on_status(status)) {
    slot.status_writer = writer;
    slot.last_status_at_s = written_at_s;
    slot.accepted_once = true;
    slot.last_kpi_at = Clock::now();
    send_first_command(slot, pending);
  }
}

void FleetAgent::Impl::flush_held_answers() {
  if (held_answers == 0) return;
  for (const auto& slot : slots) {
    with_slot(*slot, [&](Pending& pending) {
      if (!slot->held_answer) return;
      if (slot->agent.state() != UavState::waiting) {
        slot->held_answer.reset();
        --held_answers;
        return;
      }
      if (!service_reader_matched(slot->held_answer->writer)) return;
      const HeldStatus held = *slot->held_answer;
      answer_waiting(*slot, held.status, held.writer, held.written_at_s, pending);
    });
  }
}

void FleetAgent::Impl::on_registration_reader_matched(
    const fdds::PublicationMatchedStatus& status) {
  const rtps::GUID_t reader = rtps::iHandle2GUID(status.last_subscription_handle);
  {
    const std::lock_guard lock(matched_mutex);
    if (status.current_count_change > 0) {
      registration_prefixes.insert(reader.guidPrefix);
    } else if (status.current_count_change < 0) {
      const auto it = registration_prefixes.find(reader.guidPrefix);
      if (it != registration_prefixes.end()) registration_prefixes.erase(it);
    }
  }
  notify();  // start() waits for a service
}

void FleetAgent::Impl::on_hello(const msg::RegistrationStatus& hello,
                                const fdds::SampleInfo& info) {
  // The filter passes only the hellos to our writer; anything else is not ours to count.
  if (dds::registration_writer_of(hello) != registration_writer_guid) return;
  ++hellos;
  {
    const std::lock_guard lock(matched_mutex);
    hello_prefixes.insert(dds::writer_guid(info).guidPrefix);
  }
  notify();  // start() waits for the services' hellos
}

bool FleetAgent::Impl::services_heard() {
  const std::lock_guard lock(matched_mutex);
  return std::all_of(registration_prefixes.begin(), registration_prefixes.end(),
                     [&](const rtps::GuidPrefix_t& p) {
                       return matched_prefixes.count(p) == 0 || hello_prefixes.count(p) > 0;
                     });
}

std::string FleetAgent::Impl::services_unheard() {
  const std::lock_guard lock(matched_mutex);
  std::string out;
  for (const rtps::GuidPrefix_t& p :
       std::set<rtps::GuidPrefix_t>(registration_prefixes.begin(), registration_prefixes.end())) {
    if (matched_prefixes.count(p) == 0 || hello_prefixes.count(p) > 0) continue;
    out += (out.empty() ? "" : ", ") + dds::to_string(p);
  }
  return out;
}

bool FleetAgent::Impl::service_present() {
  const std::lock_guard lock(matched_mutex);
  return std::any_of(registration_prefixes.begin(), registration_prefixes.end(),
                     [&](const rtps::GuidPrefix_t& p) { return matched_prefixes.count(p) > 0; });
}

void FleetAgent::Impl::restart_flight(Slot& slot, const msg::RegistrationStatus& status,
                                      const dds::WriterGuid& writer, double written_at_s,
                                      Pending& pending) {
  if (slot.held_restart) {
    slot.held_restart.reset();
    --held_restarts;
  }
  // The agent cannot wait for the old instances' disposal to tell: content-filtered readers
  // never receive disposes in Fast DDS 2.9.
  if (slot.command_deferred) {
    slot.command_deferred = false;
    --deferred;
  }
  ++slot.resumes;
  ++resumes;
  std::vector<std::pair<dds::WriterGuid, msg::LinkKpi>> held_kpis;
  held_kpis.swap(slot.held_kpis);
  // Without kept commands (--keep-commands; batched ones are never kept) the new service has
  // no history to fly: it waits for segment 0, and the flight starts again.
  if (config.batch_id != 0 || !config.participant.overrides.command_history) {
    if (slot.agent.restart(status)) {
      slot.status_writer = writer;
      slot.last_status_at_s = written_at_s;
      slot.last_kpi_at = Clock::now();
      send_first_command(slot, pending);
    }
    return;
  }
  if (!slot.agent.resume(status)) return;
  slot.status_writer = writer;
  slot.last_status_at_s = written_at_s;
  // The new service's KPIs that came while its acceptance was held.
  for (const auto& [from, kpi] : held_kpis) {
    if (is_terminal(slot.agent.state())) break;
    if (dds::same_participant(from, writer)) act_on_kpi(slot, kpi, pending);
  }
}

void FleetAgent::Impl::on_status_writer_matched(const fdds::SubscriptionMatchedStatus& status) {
  const dds::WriterGuid writer = rtps::iHandle2GUID(status.last_publication_handle);
  {
    const std::lock_guard lock(matched_mutex);
    if (status.current_count_change > 0) {
      matched_status_writers.insert(writer);
    } else if (status.current_count_change < 0) {
      matched_status_writers.erase(writer);
    }
  }
  notify();  // run() acts on the acceptances held for a writer that is gone
}

bool FleetAgent::Impl::status_writer_matched(const dds::WriterGuid& writer) {
  const std::lock_guard lock(matched_mutex);
  return matched_status_writers.count(writer) > 0;
}

void FleetAgent::Impl::flush_held_restarts() {
  if (held_restarts == 0) return;
  for (const auto& slot : slots) {
    with_slot(*slot, [&](Pending& pending) {
      if (!slot->held_restart) return;
      if (is_terminal(slot->agent.state())) {
        slot->held_restart.reset();
        --held_restarts;
        return;
      }
      if (status_writer_matched(slot->status_writer)) return;
      agent_logger()->info(
          "uav={}: the service that accepted the flight ({}) is gone; taking "
          "the acceptance of {}",
          slot->agent.uav_id(), dds::to_string(slot->status_writer),
          dds::to_string(slot->held_restart->writer));
      slot->last_heard = Clock::now();
      const HeldStatus held = *slot->held_restart;
      restart_flight(*slot, held.status, held.writer, held.written_at_s, pending);
    });
  }
}

void FleetAgent::Impl::on_command_reader_matched(const fdds::PublicationMatchedStatus& status) {
  const rtps::GUID_t reader = rtps::iHandle2GUID(status.last_subscription_handle);
  {
    const std::lock_guard lock(matched_mutex);
    if (status.current_count_change > 0) {
      matched_prefixes.insert(reader.guidPrefix);
    } else if (status.current_count_change < 0) {
      const auto it = matched_prefixes.find(reader.guidPrefix);
      if (it != matched_prefixes.end()) matched_prefixes.erase(it);
    }
  }
  notify();  // run() sends the commands that waited for this reader
}

// --- commands and the run loop's chores ---------------------------------------------------

bool FleetAgent::Impl::service_reader_matched(const dds::WriterGuid& service_writer) {
  const std::lock_guard lock(matched_mutex);
  return matched_prefixes.count(service_writer.guidPrefix) > 0;
}

void FleetAgent::Impl::send_first_command(Slot& slot, Pending& pending) {
  // Commands are VOLATILE: one written before the service's command reader matched our
  // writer would be lost, and the UAV would stall. The first command of a flight waits.
  if (service_reader_matched(slot.status_writer)) {
    pending.command = slot.agent.next_command();
    return;
  }
  slot.command_deferred = true;
  ++deferred;
  ++commands_deferred;
  notify();
}

void FleetAgent::Impl::flush_deferred() {
  if (deferred == 0) return;
  for (const auto& slot : slots) {
    with_slot(*slot, [&](Pending& pending) {
      if (!slot->command_deferred) return;
      if (is_terminal(slot->agent.state())) {
        slot->command_deferred = false;
        --deferred;
      } else if (service_reader_matched(slot->status_writer)) {
        slot->command_deferred = false;
        --deferred;
        pending.command = slot->agent.next_command();
      }
    });
  }
}

void FleetAgent::Impl::check_timeouts() {
  const auto now = Clock::now();
  const auto limit = std::chrono::duration<double>(config.timeout_s);
  // One log line per kind of wait, naming the UAVs: a missing service times out every UAV.
  std::map<std::string, std::vector<std::uint32_t>> timed_out;
  for (const auto& slot : slots) {
    with_slot(*slot, [&](Pending&) {
      UavAgent& agent = slot->agent;
      if (is_terminal(agent.state()) || now - slot->last_heard <= limit) return;
      std::string waiting_for, detail;
      if (agent.state() == UavState::waiting) {
        waiting_for = "its RegistrationStatus";

      } else if (slot->command_deferred) {
        waiting_for = "the service's speed_command reader to match";
      } else {
        waiting_for = "a KPI";
        detail = " (of segment " + std::to_string(agent.segments_done()) + ")";
      }
      agent.fail(FailureKind::timed_out,
                 fmt::format("nothing from the service for {:g} s while waiting for {}{}",
                             config.timeout_s, waiting_for, detail));
      timed_out[waiting_for].push_back(agent.uav_id());
    });
  }
  for (const auto& [waiting_for, ids] : timed_out) {
    agent_logger()->error(
        "uavs={}: timed out, nothing from the service for {:g} s while waiting "
        "for {}",
        format_uav_ids(ids), config.timeout_s, waiting_for);
  }
}

}  // namespace skylink::agent
