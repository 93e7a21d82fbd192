// Private to fleet_agent*.cpp: the state behind FleetAgent. One Slot per UAV (its learner and
// what the host knows of its exchange with the service), and Impl: the participant, the
// listeners and the fleet-wide counters.
#pragma once

#include <fastdds/rtps/common/Time_t.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <unordered_map>
#include <vector>

#include "command_outbox.hpp"
#include "skylink/agent/fleet_agent.hpp"
#include "skylink/agent/uav_agent.hpp"
#include "skylink/batch.h"
#include "skylink/dds/writer_identity.hpp"

namespace skylink::agent {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
using Clock = std::chrono::steady_clock;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

// Now on the clock DDS source timestamps use (the system clock), in seconds.
double now_source_s();

// A status the host does not act on yet, with who wrote it and when (source clock).
struct HeldStatus {
  msg::RegistrationStatus status;
  dds::WriterGuid writer;
  double written_at_s = 0.0;
};

// One UAV: its learner and what the host knows about its exchange with the service.
struct Slot {
  Slot(std::uint32_t uav_id, std::uint64_t rd_seed, const AgentProfile& profile)
      : agent(uav_id, rd_seed, profile) {}

  std::mutex mutex;  // guards everything below; the listeners and run() take it
  UavAgent agent;
  dds::WriterGuid status_writer;  // the writer of the status that started the current flight
  double registered_at_s = 0.0;   // source clock when the registration was written
  double last_status_at_s = 0.0;  // source time of the status acted on last
  Clock::time_point last_heard{};
  bool accepted_once = false;  // the service took the registration at least once
  // The first answer, from a participant whose speed_command reader has not matched ours
  // (yet): held until it has (a service), never acted on otherwise.
  std::optional<HeldStatus> held_answer;
  // An acceptance from another service than status_writer's, held until that one's status
  // writer is gone (a restarted service; or an impostor, while the real one still runs).
  std::optional<HeldStatus> held_restart;
  bool command_deferred = false;
  // KPIs from another participant than the flight's service: a restarted service may fly
  // the segment before the agent takes (or even reads) its acceptance. Those of the
  // participant whose acceptance is taken are acted on then; the others never are.
  std::vector<std::pair<dds::WriterGuid, msg::LinkKpi>> held_kpis;
  // The longest wait for a KPI: since the previous KPI, or since the acceptance.
  Clock::time_point last_kpi_at{};
  double longest_kpi_gap_s = 0.0;
  std::uint32_t longest_gap_segment = 0;  // the segment whose KPI ended it
  std::uint32_t resumes = 0;              // new services that took the flight over
  // The last command written (FleetConfig::on_loop): its segment and when.
  std::uint32_t command_segment = 0;
  Clock::time_point command_written{};
};

struct FleetAgent::Impl {
  Impl(const AgentProfile& p, FleetConfig c);
  // The sender first (no write after this), then the entities: listeners and slots outlive
  // them.
  ~Impl() {
    outbox.stop();
    // The kept command histories first: deleting a writer that holds a large
    // TRANSIENT_LOCAL history made Fast DDS 2.9 spin for minutes building GAPs
    // (StatefulWriter::add_gaps_for_holes_in_history_) at every heartbeat.
    std::size_t removed = 0;
    if (command_writer != nullptr) command_writer->clear_history(&removed);
    participant.reset();
  }

  Slot* find(std::uint32_t uav_id) const {
    const auto it = by_id.find(uav_id);
    return it == by_id.end() ? nullptr : it->second;
  }
  void notify() {
    {
      const std::lock_guard lock(wake_mutex);
      ++wake_epoch;
    }
    wake.notify_all();
  }

  // DDS writes decided under a slot's lock and made after it is released: a write may be
  // delivered in the writing thread (intra-process, synchronous writers), straight into a
  // listener that takes the same lock.
  struct Pending {
    std::optional<SpeedChoice> command;
    bool ended = false;    // the UAV became done or failed in this step
    bool dispose = false;  // withdraw its registration
  };
  // Runs step(pending) under the slot's lock, notes a transition to done/failed, then writes.
  // With `gathered`, a command is added there for the caller to post (a batch take).
  template <class Step>
  void with_slot(Slot& slot, Step&& step, std::vector<msg::SpeedCommand>* gathered = nullptr);
  void complete(Slot& slot, const Pending& pending, std::vector<msg::SpeedCommand>* gathered);
  void write_command(const msg::SpeedCommand& command);
  // Batched delivery: SpeedCommandBatch samples of at most MAX_BATCH_UAVS commands each.
  void write_command_batches(const std::vector<msg::SpeedCommand>& queued);
  void create_batch_endpoints();

  void take_kpis(fdds::DataReader& reader);
  void take_kpi_batches(fdds::DataReader& reader);
  // One KPI from `writer`, per-UAV or from a batch.
  void handle_kpi(const msg::LinkKpi& sample, const dds::WriterGuid& writer,
                  std::vector<msg::SpeedCommand>* gathered);
  void take_statuses(fdds::DataReader& reader);
  void on_hello(const msg::RegistrationStatus& hello, const fdds::SampleInfo& info);
  void on_command_reader_matched(const fdds::PublicationMatchedStatus& status);
  void on_registration_reader_matched(const fdds::PublicationMatchedStatus& status);
  // A service is there: one participant reads both our registrations and our commands.
  bool service_present();
  // Whether every service present said hello to our registration writer (status.idl).
  bool services_heard();
  // The participants of the services present that did not, for the log.
  std::string services_unheard();
  // Acts on the held first answers whose writer's participant now reads our commands.
  void flush_held_answers();
  void answer_waiting(Slot& slot, const msg::RegistrationStatus& status,
                      const dds::WriterGuid& writer, double written_at_s, Pending& pending);
  void handle_status(Slot& slot, const msg::RegistrationStatus& status,
                     const fdds::SampleInfo& info, Pending& pending);
  bool service_reader_matched(const dds::WriterGuid& service_writer);
  void send_first_command(Slot& slot, Pending& pending);
  void flush_deferred();
  // Acts on the held acceptances whose first service's status writer is no longer matched.
  void flush_held_restarts();
  void on_status_writer_matched(const fdds::SubscriptionMatchedStatus& status);
  bool status_writer_matched(const dds::WriterGuid& writer);
  // A new acceptance of a flying UAV (a restarted service, or a standby that took over): a
  // per-UAV flight whose commands are kept resumes where it is; any other starts again from
  // segment 0.
  void restart_flight(Slot& slot, const msg::RegistrationStatus& status,
                      const dds::WriterGuid& writer, double written_at_s, Pending& pending);
  // A KPI of the slot's flight from its service (under the slot's lock).
  void act_on_kpi(Slot& slot, const msg::LinkKpi& sample, Pending& pending);
  void check_timeouts();

  struct KpiListener : fdds::DataReaderListener {
    explicit KpiListener(Impl& i) : impl(i) {}
    void on_data_available(fdds::DataReader* reader) override { impl.take_kpis(*reader); }
    Impl& impl;
  };
  struct KpiBatchListener : fdds::DataReaderListener {
    explicit KpiBatchListener(Impl& i) : impl(i) {}
    void on_data_available(fdds::DataReader* reader) override { impl.take_kpi_batches(*reader); }
    Impl& impl;
  };
  struct StatusListener : fdds::DataReaderListener {
    explicit StatusListener(Impl& i) : impl(i) {}
    void on_data_available(fdds::DataReader* reader) override { impl.take_statuses(*reader); }
    void on_subscription_matched(fdds::DataReader*,
                                 const fdds::SubscriptionMatchedStatus& status) override {
      impl.on_status_writer_matched(status);
    }
    Impl& impl;
  };
  struct CommandListener : fdds::DataWriterListener {
    explicit CommandListener(Impl& i) : impl(i) {}
    void on_publication_matched(fdds::DataWriter*,
                                const fdds::PublicationMatchedStatus& status) override {
      impl.on_command_reader_matched(status);
    }
    Impl& impl;
  };
  struct RegistrationListener : fdds::DataWriterListener {
    explicit RegistrationListener(Impl& i) : impl(i) {}
    void on_publication_matched(fdds::DataWriter*,
                                const fdds::PublicationMatchedStatus& status) override {
      impl.on_registration_reader_matched(status);
    }
    Impl& impl;
  };

  const AgentProfile& profile;
  FleetConfig config;
  std::vector<std::unique_ptr<Slot>> slots;
  std::unordered_map<std::uint32_t, Slot*> by_id;

  std::atomic<std::uint64_t> kpi_samples{0}, kpi_foreign{0}, kpi_ignored{0}, status_samples{0},
      status_foreign{0}, status_stale{0}, commands{0}, commands_deferred{0}, status_not_ours{0},
      status_impostor{0}, kpi_impostor{0}, restarts_held{0}, kpi_batches{0}, kpi_batches_foreign{0},
      command_batches{0}, resumes{0}, kpis_held_for_resume{0}, hellos{0};
  std::uint32_t command_round = 0;  // SpeedCommandBatch::round; the sender thread's
  std::atomic<std::size_t> held_restarts{0};
  std::atomic<std::size_t> held_answers{0};
  std::atomic<std::size_t> terminal{0};
  std::atomic<std::size_t> deferred{0};
  std::atomic<bool> stop_requested{false};
  std::atomic<bool> stopping{false};  // listeners drop samples from here on
  std::atomic<int> stop_signal{0};
  bool started = false;

  std::mutex wake_mutex;
  std::condition_variable wake;
  std::uint64_t wake_epoch = 0;  // guarded by wake_mutex

  std::mutex matched_mutex;
  std::multiset<rtps::GuidPrefix_t> matched_prefixes;       // participants reading our commands
  std::multiset<rtps::GuidPrefix_t> registration_prefixes;  // ... reading our registrations
  std::set<dds::WriterGuid> matched_status_writers;         // services answering registrations
  std::set<rtps::GuidPrefix_t> hello_prefixes;  // ... that said they read our registrations

  // Every SpeedCommand goes out through it; alive whenever a listener can run.
  CommandOutbox outbox{[this](const std::vector<msg::SpeedCommand>& queued) {
    if (config.batch_id != 0) {
      write_command_batches(queued);
      return;
    }
    for (const msg::SpeedCommand& c : queued) write_command(c);
  }};

  KpiListener kpi_listener{*this};
  KpiBatchListener kpi_batch_listener{*this};
  StatusListener status_listener{*this};
  CommandListener command_listener{*this};
  RegistrationListener registration_listener{*this};
  // Declared last, destroyed first: deleting it deletes the readers and writers below.
  std::unique_ptr<dds::Participant> participant;
  fdds::DataReader* kpi_reader = nullptr;
  fdds::DataReader* status_reader = nullptr;
  fdds::DataWriter* command_writer = nullptr;
  fdds::DataWriter* registration_writer = nullptr;
  fdds::DataReader* kpi_batch_reader = nullptr;      // batched delivery, else null
  fdds::DataWriter* command_batch_writer = nullptr;  // batched delivery, else null
  rtps::GuidPrefix_t own_prefix;  // the participant's: a batch of ours carries it
  // The registration writer's GUID: the key of every status that answers this process.
  dds::WriterGuid registration_writer_guid;
};

template <class Step>
void FleetAgent::Impl::with_slot(Slot& slot, Step&& step,
                                 std::vector<msg::SpeedCommand>* gathered) {
  Pending pending;
  {
    const std::lock_guard lock(slot.mutex);
    const bool was_over = is_terminal(slot.agent.state());
    step(pending);
    if (!was_over && is_terminal(slot.agent.state())) {
      pending.ended = true;
      // The mission is over for this agent: withdraw the registration, so a restarted service
      // does not take it up again. Not for a registration the service never took: the uav_id
      // may be another agent's.
      pending.dispose = slot.accepted_once;
      pending.command.reset();
    }
  }
  complete(slot, pending, gathered);
}

}  // namespace skylink::agent
