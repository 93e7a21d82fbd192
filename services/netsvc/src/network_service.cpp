#include "skylink/netsvc/network_service.hpp"

#include <algorithm>
#include <atomic>
#include <limits>
#include <mutex>
#include <stdexcept>

#include "command_batch.hpp"
#include "counters.hpp"
#include "dds_listeners.hpp"
#include "fleet_store.hpp"
#include "fleet_writers.hpp"
#include "kpi_hold.hpp"
#include "latency_window.hpp"
#include "registration_desk.hpp"
#include "segment_flight.hpp"
#include "service_metrics.hpp"
#include "shard_speakers.hpp"
#include "skylink/batchPubSubTypes.h"
#include "skylink/commandPubSubTypes.h"
#include "skylink/config/load_scenario.hpp"
#include "skylink/config/validate_scenario.hpp"
#include "skylink/dds/participant.hpp"
#include "skylink/dds/topics.hpp"
#include "skylink/dds/uav_id_filter.hpp"
#include "skylink/netsvc/loggers.hpp"
#include "skylink/netsvc/registration_check.hpp"
#include "timer_thread.hpp"
#include "worker_pool.hpp"

namespace skylink::netsvc {

namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;

namespace {

// Service endpoints hold an instance per UAV the service knows, finished ones lingering and
// rejected registrations included: twice the live fleet (docs/dds.md, "Service").
constexpr int kInstanceHeadroom = 2;
constexpr auto kAckTimeout = std::chrono::seconds(2);
constexpr auto kDrainTimeout = std::chrono::seconds(30);

Clock::duration seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

// What is due (expiry, disposal, held KPIs past their deadline) is popped at a tenth of the
// shorter of the two times, within [5 ms, 500 ms].
Clock::duration expiry_interval(const ServiceConfig& c) {
  double shortest_s = c.command_deadline_s;
  if (c.done_linger_s > 0.0) shortest_s = std::min(shortest_s, c.done_linger_s);
  return seconds(std::clamp(shortest_s / 10.0, 0.005, 0.5));
}

// The store's publisher for the whole life of the service: the writers while configured. The
// store and the KPI hold outlive the writers, so that stats() and uav_state() can be called
// at any time; nothing publishes once the writers are gone (the threads are stopped).
// A silent standby's outlet has no writers (its own are not given to it until the
// takeover): what it decides goes nowhere, and no KPI is held for a reader.
class WritersOutlet final : public FleetPublisher {
 public:
  bool publish(const FleetEvent& event) override {
    FleetWriters* w = writers.load(std::memory_order_acquire);
    return w != nullptr && w->publish(event);
  }
  bool kpi_reader_of(const dds::WriterGuid& participant, bool batched) const override {
    FleetWriters* w = writers.load(std::memory_order_acquire);
    return w == nullptr || w->kpi_reader_of(participant, batched);
  }
  void expect_batch_kpis(const BatchKey& batch, std::size_t commands) override {
    FleetWriters* w = writers.load(std::memory_order_acquire);
    if (w != nullptr) w->expect_batch_kpis(batch, commands);
  }

  // Set by configure() (a primary) or a standby's takeover, cleared by shutdown() with no
  // thread running.
  std::atomic<FleetWriters*> writers{nullptr};
};

// A standby takes over no earlier than this after activate: discovery has shown it the
// speaker of its shard by then, if there is one (Fast DDS announces a new participant five
// times at 100 ms).
constexpr auto kStandbyGrace = std::chrono::seconds(2);
constexpr auto kTakeoverCheck = std::chrono::milliseconds(50);

// With DDS Security the uav_id allocation binds ids to certificate subjects, which a
// participant's GUID prefix carries (dds::prefix_from_subject). The service's own prefix
// checks that reading: computed from its own subject, the bits must be its own prefix's.
void bind_identities_to_certificates(const ServiceConfig& service, dds::Participant& participant,
                                     ParticipantDirectory& directory) {
  const std::string& own = participant.security_identity().subject;
  if (!dds::prefix_from_subject(participant.domain_participant().guid().guidPrefix,
                                dds::subject_guid_bits(own))) {
    throw std::runtime_error(
        "security: the service's GUID prefix does not carry its certificate "
        "subject " +
        own + ": cannot tell authenticated identities apart");
  }
  std::vector<std::pair<std::string, dds::SubjectGuidBits>> subjects;
  for (const UavIdAllocation& a : service.uav_id_owners) {
    subjects.emplace_back(a.identity, dds::subject_guid_bits(a.identity));
  }
  directory.identify_by_certificate(std::move(subjects));
}

}  // namespace

const char* lifecycle_name(Lifecycle state) {
  switch (state) {
    case Lifecycle::unconfigured:
      return "unconfigured";
    case Lifecycle::inactive:
      return "inactive";
    case Lifecycle::active:
      return "active";
    case Lifecycle::finalized:
      return "finalized";
  }
  return "?";
}

struct NetworkService::Impl {
  explicit Impl(NetsvcConfig c) : config(std::move(c)) {}

  void require(Lifecycle expected, const char* what) const {
    if (lifecycle != expected) {
      throw std::logic_error(std::string("NetworkService::") + what + " in state " +
                             lifecycle_name(lifecycle) + " (needs " + lifecycle_name(expected) +
                             ")");
    }
  }

  void on_registration(const msg::Registration& sample, const dds::WriterGuid& writer,
                       Clock::time_point) {
    // A standby follows per-UAV flights only: batched commands are not kept, so a batched
    // flight starts again from segment 0 at a new service (docs/dds.md, "Hot standby").
    if (sample.batch_id() != 0 && !speaking.load()) {
      logger(kRegistryLog)
          ->debug("uav={}: batched registration; a standby does not follow it", sample.uav_id());
      return;
    }
    ++registrations_pending;
    if (!registration_thread.post([this, sample, writer](SamplerCache&) {
          writers->end_hello(writer);
          desk->handle(sample, writer);
          --registrations_pending;
        })) {
      --registrations_pending;
      logger(kRegistryLog)
          ->warn("uav={}: registration dropped: the service is stopping", sample.uav_id());
    }
  }

  // The hello (status.idl): once this reader hears a registration writer, its agent may write
  // without a copier's registration overtaking its own. A standby says it too: it follows the
  // registrations, so the one it hears first must be the owner's as well. Written on the
  // registration thread, after every registration taken before the match.
  void on_registration_writer(const dds::WriterGuid& writer, bool matched) {
    registration_thread.post([this, writer, matched](SamplerCache&) {
      if (matched) {
        writers->hello(writer);
      } else {
        writers->end_hello(writer);
      }
    });
  }

  void on_command(const msg::SpeedCommand& command, const dds::WriterGuid& writer,
                  Clock::time_point received, double written_s) {
    Counters::bump(counters.commands_received);
    const CommandRequest request{command.uav_id(),
                                 command.segment_index(),
                                 command.speed_mps(),
                                 writer,
                                 received,
                                 std::nullopt,
                                 written_s};
    FleetStore::CommandOutcome outcome = store.accept_command(request);
    if (auto* ticket = std::get_if<SegmentTicket>(&outcome)) fly(*ticket);
    changes.notify();
  }

  // An accepted command's segment, to a worker; failed if the pool is stopped.
  void fly(const SegmentTicket& ticket) {
    if (!workers.post([this, t = ticket](SamplerCache& samplers) mutable {
          flight->fly(std::move(t), samplers);
        })) {
      store.fail_segment(ticket, "the worker pool is stopped");
    }
  }

  // Every entry goes through accept_command as a per-UAV command of the batch's writer; the
  // accepted ones' KPIs are announced to the batcher before any of them can be flown.
  void on_command_batch(const msg::SpeedCommandBatch& batch, const dds::WriterGuid& writer,
                        Clock::time_point received) {
    Counters::bump(counters.command_batches_received);
    counters.commands_received.fetch_add(batch.commands().size(), std::memory_order_relaxed);
    std::vector<FleetStore::CommandOutcome> outcomes =
        accept_command_batch(store, batch, writer, received);
    std::size_t accepted = 0;
    for (const auto& outcome : outcomes) accepted += std::holds_alternative<SegmentTicket>(outcome);
    outlet.expect_batch_kpis({batch.batch_id(), writer.guidPrefix}, accepted);
    for (const auto& outcome : outcomes) {
      if (const auto* ticket = std::get_if<SegmentTicket>(&outcome)) fly(*ticket);
    }
    changes.notify();
  }

  std::string speaker_tag() const {
    return netsvc::speaker_tag(config.service.partition, config.service.shard_uav_ids);
  }

  // The service's writers, made at configure. A primary's speak at once. A standby's stay
  // silent until its takeover: the outlet does not see them, so nothing is written, and the
  // status writer carries a standby's tag, which no other standby counts as a speaker. Made
  // this early, every agent's readers have matched them by the takeover, which then writes
  // at once, with no discovery round. KPIs held until an agent's reader matched are released
  // on the timer thread, never on the DDS thread that reports the match. When the timer does
  // not run (inactive, or deactivating), nothing is held or deactivate() releases it.
  void create_writers(bool speak_now) {
    writers = std::make_unique<FleetWriters>(
        *participant, counters,
        speak_now ? speaker_tag()
                  : standby_tag(config.service.partition, config.service.shard_uav_ids));
    writers->on_new_kpi_participant([this](const dds::WriterGuid& reader, bool batched) {
      timer.schedule(Clock::now(), [this, reader, batched] { flight->release(reader, batched); });
    });
    // A batch's flush bound runs on the timer thread; when the timer does not run, the
    // batcher writes at once.
    writers->set_batch_schedule([this](Clock::time_point due, std::function<void()> task) {
      return timer.schedule(due, std::move(task));
    });
    if (speak_now) speak();
  }

  void speak() {
    outlet.writers.store(writers.get(), std::memory_order_release);
    speaking = true;
  }

  // A standby, on the timer thread: takes the shard's flights over once no other service
  // speaks for it, then writes the last KPIs as the agents' readers match the new writer.
  void check_takeover() {
    if (speaking.load()) {
      if (!kpis_to_reassert) return;
      const std::size_t left = store.reassert_kpis(
          [this](const dds::WriterGuid& owner) { return writers->kpi_reader_of(owner, false); });
      kpis_to_reassert = left > 0 && Clock::now() < reassert_until;
      if (left > 0 && !kpis_to_reassert) {
        logger(kNetsvcLog)
            ->warn(
                "takeover: {} agents' KPI readers did not match within {} s; their last "
                "KPIs are not written again",
                left, config.service.command_deadline_s);
      }
      return;
    }
    if (Clock::now() - active_since < kStandbyGrace || speakers->count() > 0) return;
    const auto started = Clock::now();
    if (!writers->retag(speaker_tag())) {
      logger(kDdsLog)->warn(
          "takeover: the registration_status writer's USER_DATA could not be set to '{}'; "
          "another standby of the shard would not see this service speak",
          speaker_tag());
    }
    speak();
    const std::size_t flights = store.reassert_statuses();
    kpis_to_reassert = flights > 0;
    reassert_until = Clock::now() + seconds(config.service.command_deadline_s);
    logger(kNetsvcLog)
        ->warn(
            "takeover: no other service speaks for shard '{}'; this standby now flies its {} "
            "live flights ({:.1f} ms)",
            config.service.shard_uav_ids.empty() ? "all" : config.service.shard_uav_ids, flights,
            std::chrono::duration<double, std::milli>(Clock::now() - started).count());
    changes.notify();
  }

  // Runs on the timer thread.
  void pop_due() {
    const Clock::time_point now = Clock::now();
    flight->release_due(now);
    store.expire_due(now);
  }

  void log_summary() {
    store.log_suppressed(Clock::now());
    const ServiceStats now = stats();
    std::string line;
    {
      const std::lock_guard lock(summary_mutex);
      const double period_s = std::chrono::duration<double>(Clock::now() - summary_since).count();
      line = format_summary(now, summary_stats, period_s, latency.take());
      summary_stats = now;
      summary_since = Clock::now();
    }
    logger(kNetsvcLog)->info("summary: {}", line);
  }

  ServiceStats stats() const {
    ServiceStats s;
    counters.fill(s);
    store.fill(s);
    s.kpis_held = hold.size();
    return s;
  }

  void create_readers() {
    dds::ReaderOptions registration_options;
    registration_options.listener = &registration_listener;
    registration_options.mask = fdds::StatusMask::data_available();
    registration_options.mask << fdds::StatusMask::subscription_matched()
                              << fdds::StatusMask::sample_rejected()
                              << fdds::StatusMask::sample_lost();
    // A shard reads only its own uav_ids' registrations and commands through the uav_id
    // filter, and the agents need no change. Its readers take the shard profiles of
    // skylink_qos.xml ("Shards": every shard receives every UAV's samples, so they have no
    // instance or sample bound).
    const std::string& shard = config.service.shard_uav_ids;
    const std::vector<std::string> shard_parameters =
        shard.empty() ? std::vector<std::string>{}
                      : dds::uav_id_filter_parameters(dds::parse_uav_id_ranges(shard));
    const auto shard_topic = [&](dds::TopicId id, const char* topic) {
      return &participant->create_filtered_topic(id, std::string(topic) + "/shard",
                                                 dds::kUavIdFilterExpression, shard_parameters,
                                                 dds::kUavIdFilterClass);
    };
    if (!shard.empty()) {
      registration_options.filtered_topic =
          shard_topic(dds::TopicId::registration, dds::kRegistrationTopic);
      registration_options.profile_variant = dds::kShardVariant;
    }
    registration_reader =
        &participant->create_reader(dds::TopicId::registration, registration_options);
    dds::ReaderOptions command_options = registration_options;
    if (!shard.empty()) {
      command_options.filtered_topic =
          shard_topic(dds::TopicId::speed_command, dds::kSpeedCommandTopic);
    }
    command_options.listener = &command_listener;
    command_reader = &participant->create_reader(dds::TopicId::speed_command, command_options);
    // Batches are not filtered by a shard: a batch may hold UAVs of several shards, and each
    // shard serves its own entries (the others are dropped as unknown).
    dds::ReaderOptions batch_options = registration_options;
    batch_options.filtered_topic = nullptr;
    batch_options.profile_variant.clear();
    batch_options.listener = &command_batch_listener;
    command_batch_reader =
        &participant->create_reader(dds::TopicId::speed_command_batch, batch_options);
    if (config.service.role == ServiceRole::standby) create_speaker_watch();
  }

  // A standby's reader of registration_status that lets no sample through (it asks for the
  // answers to a registration writer whose GUID is all zeros: none). It is there for
  // discovery alone: a Fast DDS 2.9 Discovery Server tells a client only of the endpoints on
  // topics it has an endpoint of its own on, so without it the standby never saw the
  // primary's status writer through one, and took over 2 s after it started.
  void create_speaker_watch() {
    const std::vector<std::string> parameters = {
        dds::format_uav_id_range({1, std::numeric_limits<std::uint32_t>::max()}),
        dds::registrant_filter_parameter(dds::RegistrantOctets{})};
    dds::ReaderOptions options;
    options.filtered_topic = &participant->create_filtered_topic(
        dds::TopicId::registration_status,
        std::string(dds::kRegistrationStatusTopic) + "/speaker-watch",
        dds::kUavIdAndRegistrantFilterExpression, parameters, dds::kUavIdFilterClass);
    speaker_watch = &participant->create_reader(dds::TopicId::registration_status, options);
  }

  // Reverse order of creation; no listener runs once delete_reader returned.
  void delete_readers() {
    for (fdds::DataReader** reader :
         {&speaker_watch, &command_batch_reader, &command_reader, &registration_reader}) {
      if (*reader == nullptr) continue;
      try {
        participant->delete_reader(**reader);
      } catch (const std::exception& e) {
        logger(kDdsLog)->error("deleting a reader: {}", e.what());
      }
      *reader = nullptr;
    }
  }

  NetsvcConfig config;
  Lifecycle lifecycle = Lifecycle::unconfigured;
  Counters counters;
  ChangeNotifier changes;
  LatencyWindow latency;
  // Alive from construction to destruction: stats() and uav_state() read them at any time.
  WritersOutlet outlet;
  FleetStore store{outlet, counters, changes};
  KpiHold hold{outlet};

  std::unique_ptr<WorldCache> worlds;
  ParticipantDirectory participants;  // names of the remote participants (uav_id allocation)
  std::shared_ptr<const MissionWorld> served_world;  // the scenario's, with the served maps
  std::unique_ptr<dds::Participant> participant;
  std::unique_ptr<FleetWriters> writers;
  std::unique_ptr<RegistrationDesk> desk;
  std::unique_ptr<SegmentFlight> flight;
  std::unique_ptr<ServiceMetrics> metrics;  // service.metrics_listen; reads stats()

  TimerThread timer;   // expiry, summary, releases of held KPIs
  KpiClock kpi_clock;  // realtime: the KPIs at their due time
  WorkerPool workers;
  WorkerPool registration_thread;
  // Hot standby (service.role): whether this service writes; a standby does from its takeover.
  std::atomic<bool> speaking{false};
  std::unique_ptr<ShardSpeakers> speakers;  // standby: the shard's other speakers
  Clock::time_point active_since;
  bool kpis_to_reassert = false;  // timer thread
  Clock::time_point reassert_until;
  // Registrations posted to registration_thread and not yet handled (FleetStore keeps early
  // commands while there are any).
  std::atomic<std::uint64_t> registrations_pending{0};
  SampleListener<msg::Registration> registration_listener{
      dds::kRegistrationTopic,
      [this](const msg::Registration& s, const dds::WriterGuid& w, Clock::time_point t, double) {
        on_registration(s, w, t);
      },
      [this](const dds::WriterGuid& w, bool matched) { on_registration_writer(w, matched); }};
  SampleListener<msg::SpeedCommand> command_listener{
      dds::kSpeedCommandTopic,
      [this](const msg::SpeedCommand& c, const dds::WriterGuid& w, Clock::time_point t,
             double written_s) { on_command(c, w, t, written_s); }};
  fdds::DataReader* registration_reader = nullptr;  // owned by participant
  SampleListener<msg::SpeedCommandBatch> command_batch_listener{
      dds::kSpeedCommandBatchTopic,
      [this](const msg::SpeedCommandBatch& b, const dds::WriterGuid& w, Clock::time_point t,
             double) { on_command_batch(b, w, t); }};
  fdds::DataReader* command_reader = nullptr;        // owned by participant
  fdds::DataReader* command_batch_reader = nullptr;  // owned by participant
  fdds::DataReader* speaker_watch = nullptr;         // owned by participant; a standby's

  mutable std::mutex summary_mutex;
  ServiceStats summary_stats;
  Clock::time_point summary_since = Clock::now();
};

NetworkService::NetworkService(NetsvcConfig config)
    : impl_(std::make_unique<Impl>(std::move(config))) {}

NetworkService::~NetworkService() {
  try {
    shutdown();
  } catch (const std::exception& e) {
    logger(kNetsvcLog)->error("shutdown: {}", e.what());
  }
}

void NetworkService::configure() {
  Impl& s = *impl_;
  s.require(Lifecycle::unconfigured, "configure");
  const ServiceConfig& service = s.config.service;
  FieldErrors errors = validate_scenario(s.config.scenario);
  const FieldErrors service_errors = validate_service_config(service);
  errors.insert(errors.end(), service_errors.begin(), service_errors.end());
  if (!errors.empty()) throw InputError(std::move(errors));

  try {
    s.worlds = std::make_unique<WorldCache>(s.config.scenario);
    // The radio maps of the served altitudes (service.altitudes_m, by default the scenario's)
    // with the scenario's link are built (or loaded from the disk cache) now, not by a
    // segment: a registration at any other altitude is refused, so no map is built on a
    // worker and the maps held stay these. The world is held, so the cache never drops them.
    const RegistrationLimits registration = registration_limits(s.config);
    const Scenario& sc = s.config.scenario;
    s.served_world = s.worlds->get(sc.link.prb_uav, sc.link.target_rate_bps);
    for (const double altitude_m : registration.altitudes_m) {
      s.served_world->radio_map(altitude_m);
    }
    dds::ParticipantConfig participant_config;
    participant_config.domain_id = service.domain_id;
    participant_config.qos_file = service.qos_file;
    participant_config.name = "skylink-netsvc";
    participant_config.partition = service.partition;
    participant_config.overrides.udp_only = effective_udp_only(service);
    participant_config.overrides.fleet_size = kInstanceHeadroom * service.max_uavs;
    if (service.resume) participant_config.overrides.command_history = dds::kResumeReaderDepth;
    participant_config.on_participant = [&s](const dds::ParticipantEvent& event) {
      s.participants.update(event);
    };
    participant_config.security = service.security;
    if (service.role == ServiceRole::standby) {
      s.speakers = std::make_unique<ShardSpeakers>(s.speaker_tag());
      participant_config.on_endpoint = [&s](const dds::EndpointEvent& event) {
        s.speakers->on_endpoint(event);
      };
    }
    s.participant = std::make_unique<dds::Participant>(participant_config);
    if (service.security.enabled) {
      bind_identities_to_certificates(service, *s.participant, s.participants);
    }
    s.store.set_keep_last_kpi(service.role == ServiceRole::standby);
    StoreLimits limits;
    limits.max_uavs = service.max_uavs;
    limits.max_uavs_per_participant = service.max_uavs_per_participant;
    limits.max_live_path_vertices = service.max_live_path_vertices;
    limits.command_deadline = seconds(service.command_deadline_s);
    limits.linger = seconds(service.done_linger_s);
    // A standby admits a registration after the primary did, and the agent commands as soon
    // as the primary accepted: the standby gets commands before it admits their UAV.
    limits.keep_early_commands = service.resume || service.role == ServiceRole::standby;
    s.store.set_limits(limits);
    s.store.set_registrations_pending(&s.registrations_pending);
    s.store.set_flyer([&s](const SegmentTicket& ticket) { s.fly(ticket); });
    s.create_writers(service.role == ServiceRole::primary);
    s.desk =
        std::make_unique<RegistrationDesk>(*s.worlds, s.store, s.counters, registration,
                                           UavIdOwners(service.uav_id_owners), &s.participants);
    s.flight = std::make_unique<SegmentFlight>(service, s.store, s.hold, s.kpi_clock, s.latency,
                                               s.changes);
    if (!service.metrics_listen.empty()) {
      s.metrics = std::make_unique<ServiceMetrics>(
          service.metrics_listen,
          MetricsSource{[&s] { return s.stats(); }, service.shard_uav_ids, service.max_uavs});
      s.flight->set_metrics(s.metrics.get());
    }
  } catch (...) {
    s.metrics.reset();
    s.flight.reset();
    s.desk.reset();
    s.outlet.writers = nullptr;
    s.writers.reset();
    s.speaking = false;
    s.participant.reset();
    s.speakers.reset();
    s.served_world.reset();
    s.worlds.reset();
    throw;
  }
  s.lifecycle = Lifecycle::inactive;
  auto log = logger(kNetsvcLog);
  log->info("configured: domain={} partition='{}' qos={} clock={} workers={} max_uavs={} role={}",
            service.domain_id, service.partition,
            service.qos_file.empty() ? "embedded" : service.qos_file, clock_name(service.clock),
            effective_worker_threads(service), service.max_uavs, role_name(service.role));
  if (service.resume && !service.udp_only) {
    log->info(
        "resume: on; UDPv4 only, no shared memory (a restarted service cannot take over a "
        "killed one's shared-memory port)");
  }
  if (service.role == ServiceRole::standby) {
    log->info(
        "standby: following shard '{}' silently; taking it over when no other service speaks "
        "for it",
        service.shard_uav_ids.empty() ? "all" : service.shard_uav_ids);
  }
  if (service.security.enabled) {
    const dds::SecurityIdentity& id = s.participant->security_identity();
    log->info("security: on, identity {} (certificate valid until {}), governance {}", id.subject,
              dds::utc_text(id.not_after), service.security.files.governance);
  } else {
    log->info(
        "security: off: any participant on domain {} can read and write every Skylink "
        "topic (service.security, docs/dds.md \"Security\")",
        service.domain_id);
  }
  if (s.metrics) {
    const std::string host = service.metrics_listen.substr(0, service.metrics_listen.rfind(':'));
    log->info("metrics: http://{}:{}/metrics (Prometheus)", host, s.metrics->port());
  }
  log->debug("effective service configuration:\n{}", service_config_to_yaml(service));
  log->debug("effective scenario:\n{}", scenario_to_yaml(s.config.scenario));
}

void NetworkService::activate() {
  Impl& s = *impl_;
  s.require(Lifecycle::inactive, "activate");
  const ServiceConfig& service = s.config.service;
  s.store.set_accepting(true);
  s.hold.open();
  s.workers.start(effective_worker_threads(service), kWorkerLog);
  s.registration_thread.start(1, kRegistryLog);
  if (service.clock == ClockMode::realtime) {
    s.kpi_clock.start(
        [&s](DueSegment& due) { s.flight->complete(due.ticket, std::move(due.flown)); },
        kWorkerLog);
  }
  s.timer.every(expiry_interval(service), [&s] { s.pop_due(); });
  s.active_since = Clock::now();
  if (service.role == ServiceRole::standby)
    s.timer.every(kTakeoverCheck, [&s] { s.check_takeover(); });
  if (service.summary_period_s > 0.0) {
    s.timer.every(seconds(service.summary_period_s), [&s] { s.log_summary(); });
  }
  {
    const std::lock_guard lock(s.summary_mutex);
    s.summary_stats = s.stats();
    s.summary_since = Clock::now();
  }
  s.timer.start(kNetsvcLog);
  try {
    s.create_readers();
  } catch (...) {
    s.delete_readers();
    s.timer.stop();
    s.kpi_clock.stop();
    s.registration_thread.stop();
    s.workers.stop();
    throw;
  }
  s.lifecycle = Lifecycle::active;
  logger(kNetsvcLog)->info("active: serving registrations and commands");
}

void NetworkService::stop_accepting() {
  Impl& s = *impl_;
  s.require(Lifecycle::active, "stop_accepting");
  s.store.set_accepting(false);
  logger(kNetsvcLog)->info("stopping: no new registrations or segments");
}

void NetworkService::deactivate() {
  Impl& s = *impl_;
  s.require(Lifecycle::active, "deactivate");
  auto log = logger(kNetsvcLog);
  s.store.set_accepting(false);
  // The segments in flight: realtime KPIs waiting for their time, and KPIs waiting for an
  // agent's reader, are published now; from now on segments are completed at once.
  s.kpi_clock.flush();
  s.timer.flush();
  s.flight->release_all();
  if (!s.store.wait_idle(Clock::now() + kDrainTimeout)) {
    log->warn("deactivate: segments still in flight after {} s", kDrainTimeout.count());
  }
  s.delete_readers();
  s.workers.stop();              // runs what is still queued
  s.registration_thread.stop();  // queued registrations are answered REASON_SHUTTING_DOWN
  s.kpi_clock.stop();
  s.timer.stop();
  if (s.writers) s.writers->flush_batches();
  s.log_summary();
  s.store.dispose_all();
  if (s.writers) s.writers->wait_acknowledged(kAckTimeout);
  s.lifecycle = Lifecycle::inactive;
  log->info("inactive: every instance disposed");
}

void NetworkService::shutdown() {
  Impl& s = *impl_;
  if (s.lifecycle == Lifecycle::finalized) return;
  if (s.lifecycle == Lifecycle::active) deactivate();
  // Dependents first: the writers, then the participant (its readers are gone already).
  // The store and the KPI hold stay (empty) until the destructor.
  s.metrics.reset();
  s.flight.reset();
  s.desk.reset();
  s.outlet.writers = nullptr;
  s.writers.reset();
  s.speaking = false;
  s.participant.reset();
  s.speakers.reset();
  s.served_world.reset();
  s.worlds.reset();
  s.lifecycle = Lifecycle::finalized;
  logger(kNetsvcLog)->info("finalized: DDS entities deleted");
}

Lifecycle NetworkService::lifecycle() const {
  return impl_->lifecycle;
}

const NetsvcConfig& NetworkService::config() const {
  return impl_->config;
}

ServiceStats NetworkService::stats() const {
  return impl_->stats();
}

bool NetworkService::wait_for(const std::function<bool(const ServiceStats&)>& predicate,
                              std::chrono::milliseconds timeout) const {
  const Clock::time_point deadline = Clock::now() + timeout;
  for (;;) {
    const std::uint64_t seen = impl_->changes.generation();
    if (predicate(stats())) return true;
    if (!impl_->changes.wait_change(seen, deadline)) return predicate(stats());
  }
}

std::optional<UavState> NetworkService::uav_state(std::uint32_t uav_id) const {
  return impl_->store.state_of(uav_id);
}

int NetworkService::metrics_port() const {
  return impl_->metrics ? impl_->metrics->port() : 0;
}

std::string NetworkService::summary_line() const {
  const ServiceStats now = stats();
  const std::lock_guard lock(impl_->summary_mutex);
  const double period_s =
      std::chrono::duration<double>(Clock::now() - impl_->summary_since).count();
  return format_summary(now, impl_->summary_stats, period_s, impl_->latency.peek());
}

dds::WriterGuid NetworkService::participant_guid() const {
  if (!impl_->participant)
    throw std::logic_error("NetworkService::participant_guid: not configured");
  return impl_->participant->domain_participant().guid();
}

}  // namespace skylink::netsvc
