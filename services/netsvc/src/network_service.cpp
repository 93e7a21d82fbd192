#include "skylink/netsvc/network_service.hpp"

#include <algorithm>
#include <mutex>
#include <stdexcept>

#include "counters.hpp"
#include "dds_listeners.hpp"
#include "fleet_registry.hpp"
#include "fleet_writers.hpp"
#include "latency_window.hpp"
#include "registration_desk.hpp"
#include "segment_flight.hpp"
#include "skylink/config/load_scenario.hpp"
#include "skylink/config/validate_scenario.hpp"
#include "skylink/dds/participant.hpp"
#include "skylink/dds/topics.hpp"
#include "skylink/dds/uav_id_filter.hpp"
#include "skylink/netsvc/loggers.hpp"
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

// Expiry and disposal run at a tenth of the shorter of the two times, within [5 ms, 500 ms].
Clock::duration scan_interval(const ServiceConfig& c) {
  double shortest_s = c.command_deadline_s;
  if (c.done_linger_s > 0.0) shortest_s = std::min(shortest_s, c.done_linger_s);
  return seconds(std::clamp(shortest_s / 10.0, 0.005, 0.5));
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
    if (!registration_thread.post(
            [this, sample, writer](SamplerCache&) { desk->handle(sample, writer); })) {
      logger(kRegistryLog)
          ->warn("uav={}: registration dropped: the service is stopping", sample.uav_id());
    }
  }

  void on_command(const msg::SpeedCommand& command, const dds::WriterGuid& writer,
                  Clock::time_point received) {
    Counters::bump(counters.commands_received);
    FleetRegistry::CommandOutcome outcome = registry->accept_command(command, writer, received);
    if (auto* ticket = std::get_if<SegmentTicket>(&outcome)) {
      if (!workers.post(
              [this, t = *ticket](SamplerCache& samplers) { flight->fly(t, samplers); })) {
        registry->fail_segment(*ticket, "the worker pool is stopped");
      }
    }
    changes.notify();
  }

  void log_summary() {
    registry->log_suppressed(Clock::now());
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
    if (registry) registry->fill(s);
    return s;
  }

  void create_readers() {
    dds::ReaderOptions registration_options;
    registration_options.listener = &registration_listener;
    registration_options.mask = fdds::StatusMask::data_available();
    registration_options.mask << fdds::StatusMask::subscription_matched()
                              << fdds::StatusMask::sample_rejected()
                              << fdds::StatusMask::sample_lost();
    // A shard reads only its own uav_ids' registrations and commands, and the agents need no
    // change. The agents' writers leave the filtering to the shards' readers (writer_qos), so
    // every shard receives every UAV's samples: its readers cannot be sized for its own share
    // (max_uavs) and have no instance or sample bound (samples per instance stay bounded).
    // Sized for the share, a shard rejected the other shards' samples and UAVs expired.
    const std::string& shard = config.service.shard_uav_ids;
    const std::vector<std::string> shard_parameters =
        shard.empty() ? std::vector<std::string>{}
                      : dds::uav_id_filter_parameters(dds::parse_uav_id_ranges(shard));
    const auto shard_topic = [&](dds::TopicId id, const char* topic) {
      return &participant->create_filtered_topic(id, std::string(topic) + "/shard",
                                                 dds::kUavIdFilterExpression, shard_parameters,
                                                 dds::kUavIdFilterClass);
    };
    const auto unbounded_for_shard = [&](fdds::DataReaderQos& qos) {
      if (shard.empty()) return;
      qos.resource_limits().max_instances = 0;  // 0: no limit (Fast DDS)
      qos.resource_limits().max_samples = 0;
    };
    if (!shard.empty()) {
      registration_options.filtered_topic =
          shard_topic(dds::TopicId::registration, dds::kRegistrationTopic);
      registration_options.edit_qos = unbounded_for_shard;
    }
    registration_reader =
        &participant->create_reader(dds::TopicId::registration, registration_options);
    dds::ReaderOptions command_options = registration_options;
    if (!shard.empty()) {
      command_options.filtered_topic =
          shard_topic(dds::TopicId::speed_command, dds::kSpeedCommandTopic);
    }
    command_options.listener = &command_listener;
    // KEEP_ALL within the profile's limits (8 per UAV): Fast DDS may queue several samples of
    // one instance before the listener runs (a datagram holds many), and with KEEP_LAST a
    // flood of foreign commands for a UAV would silently push out its agent's genuine one.
    // With KEEP_ALL a full queue rejects the sample and the reliable writer sends it again.
    command_options.edit_qos = [&](fdds::DataReaderQos& qos) {
      // A shard also holds the other shards' commands until its filter drops them: KEEP_ALL
      // there filled their instances and rejected thousands of samples.
      if (shard.empty()) qos.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
      unbounded_for_shard(qos);
    };
    command_reader = &participant->create_reader(dds::TopicId::speed_command, command_options);
  }

  // Reverse order of creation; no listener runs once delete_reader returned.
  void delete_readers() {
    for (fdds::DataReader** reader : {&command_reader, &registration_reader}) {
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

  std::unique_ptr<WorldCache> worlds;
  std::unique_ptr<dds::Participant> participant;
  std::unique_ptr<FleetWriters> writers;
  std::unique_ptr<FleetRegistry> registry;
  std::unique_ptr<RegistrationDesk> desk;
  std::unique_ptr<SegmentFlight> flight;

  TimerThread timer;
  WorkerPool workers;
  WorkerPool registration_thread;
  SampleListener<msg::Registration> registration_listener{
      dds::kRegistrationTopic, [this](const msg::Registration& s, const dds::WriterGuid& w,
                                      Clock::time_point t) { on_registration(s, w, t); }};
  SampleListener<msg::SpeedCommand> command_listener{
      dds::kSpeedCommandTopic, [this](const msg::SpeedCommand& c, const dds::WriterGuid& w,
                                      Clock::time_point t) { on_command(c, w, t); }};
  fdds::DataReader* registration_reader = nullptr;  // owned by participant
  fdds::DataReader* command_reader = nullptr;       // owned by participant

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
    // The radio map of the scenario's own altitude and link is built (or loaded from the disk
    // cache) now, not by the first segment: most fleets fly it, and the first UAVs' loops do
    // not wait for it. Other altitudes come on first use.
    if (s.config.scenario.radio_map.enabled) {
      const Scenario& sc = s.config.scenario;
      s.worlds->get(sc.link.prb_uav, sc.link.target_rate_bps)->radio_map(sc.uav.altitude_m);
    }
    dds::ParticipantConfig participant_config;
    participant_config.domain_id = service.domain_id;
    participant_config.qos_file = service.qos_file;
    participant_config.name = "skylink-netsvc";
    participant_config.partition = service.partition;
    participant_config.overrides.udp_only = service.udp_only;
    participant_config.overrides.fleet_size = kInstanceHeadroom * service.max_uavs;
    s.participant = std::make_unique<dds::Participant>(participant_config);
    s.writers = std::make_unique<FleetWriters>(*s.participant);
    RegistryLimits limits;
    limits.max_uavs = service.max_uavs;
    limits.command_deadline = seconds(service.command_deadline_s);
    limits.linger = seconds(service.done_linger_s);
    s.registry = std::make_unique<FleetRegistry>(limits, *s.writers, s.counters, s.changes);
    // KPIs held until an agent's reader matched are released on the timer thread, never on
    // the DDS thread that reports the match. When the timer does not run (inactive, or
    // deactivating), nothing is held or deactivate() releases it.
    s.writers->on_new_kpi_participant([&s](const dds::WriterGuid& reader) {
      s.timer.schedule(Clock::now(), [&s, reader] { s.registry->release_held(reader); });
    });
    s.desk = std::make_unique<RegistrationDesk>(*s.worlds, *s.registry, s.counters);
    s.flight = std::make_unique<SegmentFlight>(service, *s.registry, s.timer, s.latency);
  } catch (...) {
    s.flight.reset();
    s.desk.reset();
    s.registry.reset();
    s.writers.reset();
    s.participant.reset();
    s.worlds.reset();
    throw;
  }
  s.lifecycle = Lifecycle::inactive;
  auto log = logger(kNetsvcLog);
  log->info("configured: domain={} partition='{}' qos={} clock={} workers={} max_uavs={}",
            service.domain_id, service.partition,
            service.qos_file.empty() ? "embedded" : service.qos_file, clock_name(service.clock),
            effective_worker_threads(service), service.max_uavs);
  log->debug("effective service configuration:\n{}", service_config_to_yaml(service));
  log->debug("effective scenario:\n{}", scenario_to_yaml(s.config.scenario));
}

void NetworkService::activate() {
  Impl& s = *impl_;
  s.require(Lifecycle::inactive, "activate");
  const ServiceConfig& service = s.config.service;
  s.registry->set_accepting(true);
  s.workers.start(effective_worker_threads(service), kWorkerLog);
  s.registration_thread.start(1, kRegistryLog);
  s.timer.every(scan_interval(service), [&s] { s.registry->expire_and_dispose(Clock::now()); });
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
  s.registry->set_accepting(false);
  logger(kNetsvcLog)->info("stopping: no new registrations or segments");
}

void NetworkService::deactivate() {
  Impl& s = *impl_;
  s.require(Lifecycle::active, "deactivate");
  auto log = logger(kNetsvcLog);
  s.registry->set_accepting(false);
  // The segments in flight: realtime KPIs waiting for their time, and KPIs waiting for an
  // agent's reader, are published now.
  s.timer.flush();
  s.registry->release_all_held();
  if (!s.registry->wait_idle(Clock::now() + kDrainTimeout)) {
    log->warn("deactivate: segments still in flight after {} s", kDrainTimeout.count());
  }
  s.delete_readers();
  s.workers.stop();              // runs what is still queued
  s.registration_thread.stop();  // queued registrations are answered REASON_SHUTTING_DOWN
  s.timer.stop();
  s.log_summary();
  s.registry->dispose_all();
  s.writers->wait_acknowledged(kAckTimeout);
  s.lifecycle = Lifecycle::inactive;
  log->info("inactive: every instance disposed");
}

void NetworkService::shutdown() {
  Impl& s = *impl_;
  if (s.lifecycle == Lifecycle::finalized) return;
  if (s.lifecycle == Lifecycle::active) deactivate();
  // Dependents first: the writers, then the participant (its readers are gone already).
  s.flight.reset();
  s.desk.reset();
  s.registry.reset();
  s.writers.reset();
  s.participant.reset();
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
  if (!impl_->registry) return std::nullopt;
  return impl_->registry->state_of(uav_id);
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
