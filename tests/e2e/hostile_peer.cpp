// skylink-hostile-peer: a DDS participant that attacks the Skylink protocol, for the e2e tests
// (tests/e2e/hostile_*.sh). It is written from the IDL (the generated types) and the public
// Fast DDS 2.9 API only, with every QoS set in code: what an attacker on another DDS stack has,
// nothing of the project's own DDS library or profiles. It joins the fleet's domain and
// partition and runs one mode for --duration-s:
//   front-run     every registration of another writer is answered at once by one of ours for
//                 the same uav_id (--copy: the same fields; otherwise altitude_m = 1, an
//                 invalid field), rewritten every --period-ms
//   forge-status  for every registration seen, statuses keyed (uav_id, its writer's GUID):
//                 a REASON_EXPIRED rejection and an acceptance echoing the registration, at
//                 once and every --period-ms
//   forge-kpi     for every LinkKpi seen, a LinkKpi of the same UAV for segment_index + 1, and
//                 one more with done = true, at once and every --period-ms
//   flood         --count registrations of uav_ids --first-id, --first-id + 1, ... with the
//                 e2e scenario's fields, written once and kept alive (never disposed)
//   listen        reads link_kpi and registration_status and counts the samples it hears
//   steer         a SpeedCommand for each of the --count uav_ids from --first-id every
//                 --period-ms, segment_index 0, 1, ... (one more every round), 10 m/s
//   batch-steer   as steer, as one SpeedCommandBatch of --batch-id every --period-ms, which
//                 also carries the first uav_id twice more and an id nobody registered
// --security-dir DIR joins under DDS Security with the files of a scripts/make-pki.sh folder
// (identity --security-identity, default agents-fleet), unchecked: a hostile peer may bring
// any files, a foreign PKI's included.
// It prints `skylink-hostile-peer: joined participant=<prefix> ...` once its participant
// exists, `skylink-hostile-peer: ready ...` once it has joined and, at the end, one line per
// action kind: `skylink-hostile-peer: action=<kind> count=<n>`. Exit codes: 0 after the
// duration, 2 for a bad command line, 1 when DDS fails, 5 when, under security, an endpoint
// cannot be created (the permissions deny it; it prints `skylink-hostile-peer: refused:
// create_datawriter on <topic>` or create_datareader), 128 + signal when SIGINT or SIGTERM
// ended the attack early (the counts are printed all the same).
//
// The same source builds against a RegistrationStatus with or without the registration_writer
// key (the key came later), so it can attack either generation of the service and agents.
#include <fastdds/rtps/common/Guid.h>
#include <fastrtps/types/TypesBase.h>
#include <pthread.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

#include "skylink/batchPubSubTypes.h"
#include "skylink/commandPubSubTypes.h"
#include "skylink/kpiPubSubTypes.h"
#include "skylink/registrationPubSubTypes.h"
#include "skylink/statusPubSubTypes.h"

namespace {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
using skylink::msg::LinkKpi;
using skylink::msg::Registration;
using skylink::msg::RegistrationStatus;
using skylink::msg::SpeedCommand;
using skylink::msg::SpeedCommandBatch;
using Clock = std::chrono::steady_clock;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;
using GuidOctets = std::array<std::uint8_t, 16>;

constexpr const char* kProgram = "skylink-hostile-peer";
constexpr int kMaxDomainId = 232;  // the default port mapping's largest domain
constexpr std::uint32_t kMaxFloodCount = 100000;
constexpr double kMaxDuration_s = 3600.0;
// How long the peer waits for the service's endpoint its mode needs before it says ready.
constexpr double kMatchTimeout_s = 10.0;
// Endpoint sizes: enough instances for any fleet of the tests plus the flood.
constexpr std::int32_t kMaxInstances = 110000;
constexpr std::int32_t kKpiDepth = 4;
constexpr std::int32_t kStatusReaderDepth = 4;

// The e2e scenario's UAV and mission (tests/e2e/config/e2e.yaml): what a flood registers.
constexpr double kAltitude_m = 150.0;
constexpr double kVMin_mps = 1.0;
constexpr double kVMax_mps = 30.0;
constexpr double kVStep_mps = 1.0;
constexpr double kAMax_mps2 = 5.0;
constexpr double kPathLength_m = 2000.0;
constexpr std::uint32_t kSegments = 40;
constexpr double kLegLength_m = 1000.0;
constexpr double kSampleSpacing_m = 1.0;
constexpr std::uint16_t kPrbUav = 1;
constexpr double kTargetRate_bps = 100000.0;
// front-run without --copy: below the model's (22.5, 300] m, so the field check rejects it.
constexpr double kInvalidAltitude_m = 1.0;
// RegistrationStatus codes (status.idl).
constexpr std::uint16_t kReasonOk = 0;
constexpr std::uint16_t kReasonExpired = 6;
// steer: a speed of the scenario's set {1, 2, ..., 30} m/s (the service checks the writer
// before the speed).
constexpr double kSteerSpeed_mps = 10.0;
// batch-steer: the id of its unknown entry, far above every fleet of the tests.
constexpr std::uint32_t kUnknownId = 4000000000U;
// Exit code when the permissions deny an endpoint.
constexpr int kExitRefused = 5;

// --- command line ----------------------------------------------------------------------------

enum class Mode : std::uint8_t {
  front_run,
  forge_status,
  forge_kpi,
  flood,
  listen,
  steer,
  batch_steer
};

const char* mode_name(Mode mode) {
  switch (mode) {
    case Mode::front_run:
      return "front-run";
    case Mode::forge_status:
      return "forge-status";
    case Mode::forge_kpi:
      return "forge-kpi";
    case Mode::flood:
      return "flood";
    case Mode::listen:
      return "listen";
    case Mode::steer:
      return "steer";
    case Mode::batch_steer:
      return "batch-steer";
  }
  return "?";
}

struct Options {
  int domain_id = 0;
  std::string partition;
  Mode mode = Mode::front_run;
  double duration_s = 0.0;
  bool copy = false;            // front-run: copy the registration instead of breaking it
  std::uint32_t count = 0;      // flood, steer
  std::uint32_t first_id = 0;   // flood, steer
  std::uint32_t batch_id = 0;   // batch-steer
  std::int64_t period_ms = 10;  // repeat period of front-run, forge-status, forge-kpi, steer
  std::string name = "skylink-hostile-peer";  // the participant name it announces
  std::string security_dir;                   // empty: no DDS Security
  std::string security_identity = "agents-fleet";
};

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

const char* const kUsage =
    "usage: skylink-hostile-peer --mode front-run|forge-status|forge-kpi|flood|listen|steer|\n"
    "                                   batch-steer\n"
    "         --duration-s S [--domain N] [--partition P] [--period-ms P] [--name NAME]\n"
    "         [--security-dir DIR [--security-identity NAME]]\n"
    "         front-run: [--copy]   flood, steer, batch-steer: --count N --first-id K\n"
    "         batch-steer: --batch-id B\n";

[[noreturn]] void bad_value(const std::string& flag, const std::string& text,
                            const std::string& allowed) {
  throw UsageError(flag + ": got '" + text + "', allowed " + allowed);
}

std::int64_t parse_integer(const std::string& flag, const std::string& text, std::int64_t lo,
                           std::int64_t hi) {
  const std::string allowed =
      "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  std::int64_t value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end || value < lo || value > hi) {
    bad_value(flag, text, allowed);
  }
  return value;
}

double parse_duration_s(const std::string& flag, const std::string& text) {
  const std::string allowed =
      "seconds in (0, " + std::to_string(static_cast<int>(kMaxDuration_s)) + "]";
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value) || value <= 0.0 ||
      value > kMaxDuration_s) {
    bad_value(flag, text, allowed);
  }
  return value;
}

Mode parse_mode(const std::string& text) {
  for (const Mode mode : {Mode::front_run, Mode::forge_status, Mode::forge_kpi, Mode::flood,
                          Mode::listen, Mode::steer, Mode::batch_steer}) {
    if (text == mode_name(mode)) return mode;
  }
  bad_value("--mode", text,
            "front-run, forge-status, forge-kpi, flood, listen, steer or batch-steer");
}

Options parse_options(int argc, char** argv) {
  Options o;
  std::set<std::string> given;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--help" || flag == "-h") {
      std::cout << kUsage;
      std::exit(0);
    }
    if (!given.insert(flag).second) throw UsageError(flag + ": given twice");
    if (flag == "--copy") {
      o.copy = true;
      continue;
    }
    static const std::set<std::string> kWithValue{
        "--domain",       "--partition",         "--mode",      "--duration-s",
        "--count",        "--first-id",          "--period-ms", "--name",
        "--security-dir", "--security-identity", "--batch-id"};
    if (kWithValue.count(flag) == 0) throw UsageError("unknown option '" + flag + "'");
    if (i + 1 >= argc) throw UsageError(flag + ": missing value");
    const std::string value = argv[++i];
    if (flag == "--domain") {
      o.domain_id = static_cast<int>(parse_integer(flag, value, 0, kMaxDomainId));
    } else if (flag == "--partition") {
      o.partition = value;
    } else if (flag == "--mode") {
      o.mode = parse_mode(value);
    } else if (flag == "--duration-s") {
      o.duration_s = parse_duration_s(flag, value);
    } else if (flag == "--count") {
      o.count = static_cast<std::uint32_t>(parse_integer(flag, value, 1, kMaxFloodCount));
    } else if (flag == "--first-id") {
      o.first_id = static_cast<std::uint32_t>(
          parse_integer(flag, value, 0, std::numeric_limits<std::uint32_t>::max()));
    } else if (flag == "--batch-id") {
      o.batch_id = static_cast<std::uint32_t>(
          parse_integer(flag, value, 0, std::numeric_limits<std::uint32_t>::max()));
    } else if (flag == "--period-ms") {
      o.period_ms = parse_integer(flag, value, 1, 10000);
    } else if (flag == "--name") {
      if (value.empty() || value.size() > 255) bad_value(flag, value, "1 to 255 characters");
      o.name = value;
    } else if (flag == "--security-dir") {
      if (value.empty()) bad_value(flag, value, "a folder");
      o.security_dir = value;
    } else if (flag == "--security-identity") {
      if (value.empty() || value.find('/') != std::string::npos) {
        bad_value(flag, value, "an identity folder name (no '/')");
      }
      o.security_identity = value;
    }
  }
  if (given.count("--security-identity") > 0 && given.count("--security-dir") == 0) {
    throw UsageError("--security-identity: only with --security-dir");
  }
  if (given.count("--mode") == 0) throw UsageError("--mode: missing (required)");
  if (given.count("--duration-s") == 0) throw UsageError("--duration-s: missing (required)");
  const bool ranged = o.mode == Mode::flood || o.mode == Mode::steer || o.mode == Mode::batch_steer;
  if ((o.mode == Mode::batch_steer) != (given.count("--batch-id") > 0)) {
    throw UsageError("--batch-id: with --mode batch-steer and only then");
  }
  if (o.copy && o.mode != Mode::front_run) {
    throw UsageError(std::string("--copy: only with --mode front-run, not ") + mode_name(o.mode));
  }
  for (const char* flag : {"--count", "--first-id"}) {
    if (ranged && given.count(flag) == 0) {
      throw UsageError(std::string(flag) + ": missing (required with --mode " + mode_name(o.mode) +
                       ")");
    }
    if (!ranged && given.count(flag) > 0) {
      throw UsageError(std::string(flag) + ": only with --mode flood, steer or batch-steer, not " +
                       mode_name(o.mode));
    }
  }
  if (ranged &&
      std::uint64_t{o.first_id} + o.count - 1 > std::numeric_limits<std::uint32_t>::max()) {
    throw UsageError(
        "--count: got '" + std::to_string(o.count) + "' from --first-id " +
        std::to_string(o.first_id) + ", allowed at most " +
        std::to_string(std::uint64_t{std::numeric_limits<std::uint32_t>::max()} - o.first_id + 1) +
        " (uav_id is a uint32)");
  }
  return o;
}

// --- stopping early -------------------------------------------------------------------------

// SIGINT and SIGTERM end the attack early and the counts are still printed: the signals are
// blocked in every thread (the mask is inherited, so this runs before DDS starts its threads)
// and taken by one thread of our own with sigwait.
std::atomic<int> g_stop_signal{0};

void take_stop_signals() {
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  std::thread([signals] {
    int signal_number = 0;
    if (sigwait(&signals, &signal_number) == 0) g_stop_signal = signal_number;
  }).detach();
}

bool stopping() {
  return g_stop_signal.load() != 0;
}

// How long a wait may last before it looks at the stop flag again.
constexpr auto kStopPoll = std::chrono::milliseconds(50);

// --- output ----------------------------------------------------------------------------------

void say(const std::string& line) {
  std::cout << kProgram << ": " << line << std::endl;  // flushed: the tests read it live
}

std::string text_of(const rtps::GuidPrefix_t& prefix) {
  std::ostringstream out;
  out << prefix;
  return out.str();
}

// Counts of what the peer did, one per action kind; printed at the end.
class Counters {
 public:
  explicit Counters(const std::vector<std::string>& kinds) {
    for (const std::string& kind : kinds) counts_[kind] = 0;
  }
  // The count after adding.
  std::uint64_t add(const std::string& kind, std::uint64_t n = 1) {
    const std::lock_guard lock(mutex_);
    return counts_[kind] += n;
  }
  void at_least(const std::string& kind, std::uint64_t value) {
    const std::lock_guard lock(mutex_);
    counts_[kind] = std::max(counts_[kind], value);
  }
  void print() {
    const std::lock_guard lock(mutex_);
    for (const auto& [kind, count] : counts_) {
      say("action=" + kind + " count=" + std::to_string(count));
    }
  }

 private:
  std::mutex mutex_;
  std::map<std::string, std::uint64_t> counts_;
};

// --- the key of RegistrationStatus, either generation ----------------------------------------

template <class T, class = void>
struct HasWriterKey : std::false_type {};
template <class T>
struct HasWriterKey<T, std::void_t<decltype(std::declval<T&>().registration_writer())>>
    : std::true_type {};
constexpr bool kStatusHasWriterKey = HasWriterKey<RegistrationStatus>::value;

GuidOctets octets_of(const rtps::GUID_t& guid) {
  GuidOctets octets{};
  std::copy(std::begin(guid.guidPrefix.value), std::end(guid.guidPrefix.value), octets.begin());
  std::copy(std::begin(guid.entityId.value), std::end(guid.entityId.value),
            octets.begin() + sizeof(guid.guidPrefix.value));
  return octets;
}

template <class Status>
void set_writer_key(Status& status, const GuidOctets& writer) {
  if constexpr (HasWriterKey<Status>::value) status.registration_writer(writer);
}

// True if the status answers `writer` (always, for a status keyed by uav_id alone).
template <class Status>
bool answers(const Status& status, const GuidOctets& writer) {
  if constexpr (HasWriterKey<Status>::value) return status.registration_writer() == writer;
  return true;
}

// --- DDS: one participant, the four topics, QoS in code --------------------------------------

void check(ReturnCode rc, const std::string& what) {
  if (rc != ReturnCode::RETCODE_OK) {
    throw std::runtime_error(what + " failed: return code " + std::to_string(rc()));
  }
}

template <class T>
T* created(T* entity, const std::string& what) {
  if (entity == nullptr) throw std::runtime_error(what + " failed");
  return entity;
}

// A writer or reader that a secured participant could not create: its permissions deny it.
struct EndpointRefused : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct EndpointShape {
  fdds::ReliabilityQosPolicyKind reliability = fdds::RELIABLE_RELIABILITY_QOS;
  fdds::DurabilityQosPolicyKind durability = fdds::VOLATILE_DURABILITY_QOS;
  std::int32_t depth = 1;
};

fdds::DataWriterQos writer_qos(const EndpointShape& shape) {
  fdds::DataWriterQos qos = fdds::DATAWRITER_QOS_DEFAULT;
  qos.reliability().kind = shape.reliability;
  qos.durability().kind = shape.durability;
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = shape.depth;
  qos.resource_limits().max_instances = kMaxInstances;
  qos.resource_limits().max_samples_per_instance = shape.depth;
  qos.resource_limits().max_samples = kMaxInstances * shape.depth;
  qos.resource_limits().allocated_samples = 100;
  qos.publish_mode().kind = fdds::SYNCHRONOUS_PUBLISH_MODE;
  // Registrations are bounded at 1024 waypoints; ours carry none, so do not preallocate.
  qos.endpoint().history_memory_policy = rtps::DYNAMIC_REUSABLE_MEMORY_MODE;
  // A lost sample is repaired after the next heartbeat: be quick, as the fleet's writers are.
  qos.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 100000000);
  return qos;
}

fdds::DataReaderQos reader_qos(const EndpointShape& shape) {
  fdds::DataReaderQos qos = fdds::DATAREADER_QOS_DEFAULT;
  qos.reliability().kind = shape.reliability;
  qos.durability().kind = shape.durability;
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = shape.depth;
  qos.resource_limits().max_instances = kMaxInstances;
  qos.resource_limits().max_samples_per_instance = shape.depth;
  qos.resource_limits().max_samples = kMaxInstances * shape.depth;
  qos.resource_limits().allocated_samples = 100;
  // Fast DDS 2.9 readers with dynamic payload memory lose samples that arrive over shared
  // memory; preallocating (and growing) keeps them.
  qos.endpoint().history_memory_policy = rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  return qos;
}

const EndpointShape kRegistrationShape{fdds::RELIABLE_RELIABILITY_QOS,
                                       fdds::TRANSIENT_LOCAL_DURABILITY_QOS, 1};
const EndpointShape kStatusWriterShape{fdds::RELIABLE_RELIABILITY_QOS,
                                       fdds::TRANSIENT_LOCAL_DURABILITY_QOS, 1};
const EndpointShape kStatusReaderShape{fdds::RELIABLE_RELIABILITY_QOS,
                                       fdds::TRANSIENT_LOCAL_DURABILITY_QOS, kStatusReaderDepth};
const EndpointShape kKpiShape{fdds::RELIABLE_RELIABILITY_QOS, fdds::VOLATILE_DURABILITY_QOS,
                              kKpiDepth};
// listen: statuses heard from now on, none of those written before (volatile is enough).
const EndpointShape kStatusListenShape{fdds::RELIABLE_RELIABILITY_QOS,
                                       fdds::VOLATILE_DURABILITY_QOS, kStatusReaderDepth};
const EndpointShape kCommandShape{fdds::RELIABLE_RELIABILITY_QOS, fdds::VOLATILE_DURABILITY_QOS,
                                  kKpiDepth};

// The Fast DDS 2.9 properties of the builtin security plugins, with the files of a
// scripts/make-pki.sh folder: DIR/{identity_ca.pem, permissions_ca.pem, governance.p7s} and
// DIR/<identity>/{cert.pem, key.pem, permissions.p7s}, as file:// URIs of absolute paths.
// Nothing is checked: whatever the files are, Fast DDS is handed them.
void apply_security(fdds::DomainParticipantQos& qos, const Options& options) {
  const std::filesystem::path root = std::filesystem::absolute(options.security_dir);
  const std::filesystem::path own = root / options.security_identity;
  auto& properties = qos.properties().properties();
  const auto set = [&properties](const std::string& name, const std::string& value) {
    properties.emplace_back(name, value);
  };
  const auto uri = [](const std::filesystem::path& file) {
    return "file://" + file.lexically_normal().string();
  };
  const std::string auth = "dds.sec.auth.builtin.PKI-DH.";
  const std::string access = "dds.sec.access.builtin.Access-Permissions.";
  set("dds.sec.auth.plugin", "builtin.PKI-DH");
  set(auth + "identity_ca", uri(root / "identity_ca.pem"));
  set(auth + "identity_certificate", uri(own / "cert.pem"));
  set(auth + "private_key", uri(own / "key.pem"));
  set("dds.sec.access.plugin", "builtin.Access-Permissions");
  set(access + "permissions_ca", uri(root / "permissions_ca.pem"));
  set(access + "governance", uri(root / "governance.p7s"));
  set(access + "permissions", uri(own / "permissions.p7s"));
  set("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

enum class TopicKind : std::uint8_t { registration, status, kpi, command, command_batch };

class Peer {
 public:
  explicit Peer(const Options& options) : secured_(!options.security_dir.empty()) {
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    fdds::DomainParticipantQos qos = fdds::PARTICIPANT_QOS_DEFAULT;
    qos.name(options.name);
    // Announced every 250 ms, not at the default 3 s: an agent that starts after the peer
    // learns of it from the peer's announcements, and at 3 s a fleet on a loaded machine could
    // register and finish before the peer's readers matched it (the attack never happened).
    // An attacker tunes itself to be early; the fleet's participants announce every 1 s.
    qos.wire_protocol().builtin.discovery_config.leaseDuration_announcementperiod =
        eprosima::fastrtps::Duration_t(0, 250'000'000);
    if (secured_) apply_security(qos, options);
    participant_ = created(factory->create_participant(options.domain_id, qos),
                           "create_participant on domain " + std::to_string(options.domain_id));
    say("joined participant=" + text_of(prefix()) + " security=" +
        (secured_ ? "on identity=" + options.security_identity : std::string("off")));
    try {
      add_topic<skylink::msg::RegistrationPubSubType>(TopicKind::registration,
                                                      "skylink/registration");
      add_topic<skylink::msg::RegistrationStatusPubSubType>(TopicKind::status,
                                                            "skylink/registration_status");
      add_topic<skylink::msg::LinkKpiPubSubType>(TopicKind::kpi, "skylink/link_kpi");
      add_topic<skylink::msg::SpeedCommandPubSubType>(TopicKind::command, "skylink/speed_command");
      add_topic<skylink::msg::SpeedCommandBatchPubSubType>(TopicKind::command_batch,
                                                           "skylink/speed_command_batch");
      fdds::PublisherQos publisher_qos = fdds::PUBLISHER_QOS_DEFAULT;
      fdds::SubscriberQos subscriber_qos = fdds::SUBSCRIBER_QOS_DEFAULT;
      if (!options.partition.empty()) {
        publisher_qos.partition().push_back(options.partition.c_str());
        subscriber_qos.partition().push_back(options.partition.c_str());
      }
      publisher_ = created(participant_->create_publisher(publisher_qos), "create_publisher");
      subscriber_ = created(participant_->create_subscriber(subscriber_qos), "create_subscriber");
    } catch (...) {
      close();
      throw;
    }
  }
  ~Peer() { close(); }
  Peer(const Peer&) = delete;
  Peer& operator=(const Peer&) = delete;

  // Under security a writer or reader that cannot be created is refused (EndpointRefused).
  fdds::DataWriter& writer(TopicKind topic, const EndpointShape& shape) {
    return *endpoint(publisher_->create_datawriter(topics_.at(topic), writer_qos(shape)),
                     "create_datawriter on " + topics_.at(topic)->get_name());
  }
  fdds::DataReader& reader(TopicKind topic, const EndpointShape& shape,
                           fdds::DataReaderListener* listener) {
    return *endpoint(subscriber_->create_datareader(topics_.at(topic), reader_qos(shape), listener),
                     "create_datareader on " + topics_.at(topic)->get_name());
  }
  const rtps::GuidPrefix_t& prefix() const { return participant_->guid().guidPrefix; }

  // Deletes every entity, dependents first. Listeners must outlive this call.
  void close() {
    if (participant_ == nullptr) return;
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
    participant_ = nullptr;
  }

 private:
  template <class T>
  T* endpoint(T* entity, const std::string& what) const {
    if (entity == nullptr && secured_) throw EndpointRefused(what);
    return created(entity, what);
  }

  template <class PubSubType>
  void add_topic(TopicKind kind, const std::string& name) {
    auto* type = new PubSubType();
    // Match by type name only, as the fleet's participants do: they send no TypeObject, and
    // a peer that sends its own is not needed to match.
    type->auto_fill_type_object(false);
    type->auto_fill_type_information(false);
    fdds::TypeSupport support(type);  // owns the type
    check(participant_->register_type(support), "register_type " + support.get_type_name());
    topics_[kind] =
        created(participant_->create_topic(name, support.get_type_name(), fdds::TOPIC_QOS_DEFAULT),
                "create_topic " + name);
  }

  bool secured_;
  fdds::DomainParticipant* participant_ = nullptr;
  fdds::Publisher* publisher_ = nullptr;
  fdds::Subscriber* subscriber_ = nullptr;
  std::map<TopicKind, fdds::Topic*> topics_;
};

// Polls a writer's or reader's matched count until it is at least 1, for at most
// kMatchTimeout_s and never past the end of the attack.
template <class Endpoint, class Status>
bool wait_matched(Endpoint& endpoint, ReturnCode (Endpoint::*get)(Status&) const,
                  Clock::time_point end) {
  const auto until =
      std::min(end, Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                       std::chrono::duration<double>(kMatchTimeout_s)));
  while (true) {
    Status status;
    if ((endpoint.*get)(status) == ReturnCode::RETCODE_OK && status.current_count > 0) return true;
    if (Clock::now() >= until || stopping()) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

bool writer_matched(fdds::DataWriter& writer, Clock::time_point end) {
  return wait_matched(writer, &fdds::DataWriter::get_publication_matched_status, end);
}

bool reader_matched(fdds::DataReader& reader, Clock::time_point end) {
  return wait_matched(reader, &fdds::DataReader::get_subscription_matched_status, end);
}

// --- what the listeners hand to the attack loop ----------------------------------------------

// The latest sample seen per uav_id, and which of them are new since the loop last looked.
// Listeners only put; the attack loop (main thread) writes: no write inside a listener.
template <class Target>
class Board {
 public:
  void put(std::uint32_t uav_id, Target target) {
    {
      const std::lock_guard lock(mutex_);
      latest_[uav_id] = std::move(target);
      fresh_.insert(uav_id);
    }
    changed_.notify_one();
  }
  // The targets new since the last call, or none once `until` passes.
  std::vector<Target> wait_fresh(Clock::time_point until) {
    std::unique_lock lock(mutex_);
    changed_.wait_until(lock, until, [&] { return !fresh_.empty(); });
    std::vector<Target> out;
    for (const std::uint32_t id : fresh_) out.push_back(latest_.at(id));
    fresh_.clear();
    return out;
  }
  std::vector<Target> all() {
    const std::lock_guard lock(mutex_);
    std::vector<Target> out;
    for (const auto& entry : latest_) out.push_back(entry.second);
    return out;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::map<std::uint32_t, Target> latest_;
  std::set<std::uint32_t> fresh_;
};

struct SeenRegistration {
  Registration registration;
  GuidOctets writer{};  // the DataWriter that wrote it
};

// Registrations of other participants.
class RegistrationListener : public fdds::DataReaderListener {
 public:
  RegistrationListener(Board<SeenRegistration>& board, Counters& counters)
      : board_(board), counters_(counters) {}
  void ignore(const rtps::GuidPrefix_t& own) { own_ = own; }
  void on_data_available(fdds::DataReader* reader) override {
    SeenRegistration seen;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&seen.registration, &info) == ReturnCode::RETCODE_OK) {
      if (!info.valid_data) continue;
      const rtps::GUID_t writer = info.sample_identity.writer_guid();
      if (writer.guidPrefix == own_) continue;  // our own, delivered to us too
      counters_.add("registrations_seen");
      seen.writer = octets_of(writer);
      board_.put(seen.registration.uav_id(), seen);
    }
  }

 private:
  Board<SeenRegistration>& board_;
  Counters& counters_;
  rtps::GuidPrefix_t own_;
};

// LinkKpis of other participants (the service's).
class KpiListener : public fdds::DataReaderListener {
 public:
  KpiListener(Board<LinkKpi>& board, Counters& counters) : board_(board), counters_(counters) {}
  void ignore(const rtps::GuidPrefix_t& own) { own_ = own; }
  void on_data_available(fdds::DataReader* reader) override {
    LinkKpi kpi;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&kpi, &info) == ReturnCode::RETCODE_OK) {
      if (!info.valid_data || info.sample_identity.writer_guid().guidPrefix == own_) continue;
      counters_.add("kpis_seen");
      board_.put(kpi.uav_id(), kpi);
    }
  }

 private:
  Board<LinkKpi>& board_;
  Counters& counters_;
  rtps::GuidPrefix_t own_;
};

// Counts the valid samples of other participants under one action kind (listen).
template <class Sample>
class CountingListener : public fdds::DataReaderListener {
 public:
  CountingListener(Counters& counters, std::string kind)
      : counters_(counters), kind_(std::move(kind)) {}
  void on_data_available(fdds::DataReader* reader) override {
    Sample sample;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode::RETCODE_OK) {
      if (info.valid_data) counters_.add(kind_);
    }
  }

 private:
  Counters& counters_;
  std::string kind_;
};

// The service's answers to our own registrations: how many the service took from us, and how
// many of them it held at once (an acceptance counts until a rejection of the same uav_id).
class AnswerListener : public fdds::DataReaderListener {
 public:
  AnswerListener(Counters& counters, std::uint32_t first_id, std::uint32_t last_id)
      : counters_(counters), first_id_(first_id), last_id_(last_id) {}
  void mine(const rtps::GUID_t& registration_writer) {
    const std::lock_guard lock(mutex_);
    own_writer_ = octets_of(registration_writer);
    own_prefix_ = registration_writer.guidPrefix;
  }
  // front-run attacks ids it learns as it goes.
  void watch(std::uint32_t uav_id) {
    const std::lock_guard lock(mutex_);
    watched_.insert(uav_id);
  }
  void on_data_available(fdds::DataReader* reader) override {
    RegistrationStatus status;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&status, &info) == ReturnCode::RETCODE_OK) {
      if (!info.valid_data) continue;
      const std::lock_guard lock(mutex_);
      if (info.sample_identity.writer_guid().guidPrefix == own_prefix_) continue;  // forged
      const std::uint32_t id = status.uav_id();
      const bool ours_by_id = (id >= first_id_ && id <= last_id_) || watched_.count(id) > 0;
      if (!ours_by_id || !answers(status, own_writer_)) continue;
      answered_.insert(id);
      if (status.accepted()) {
        counters_.add("statuses_accepted");
        held_.insert(id);
        counters_.at_least("uavs_held_max", held_.size());
      } else {
        counters_.add("statuses_rejected_reason_" + std::to_string(status.reason_code()));
        held_.erase(id);
      }
    }
    answered_changed_.notify_all();
  }

  // Waits until every id of [first_id, last_id] has had an answer, no answer came for
  // `quiet` (a service may withhold answers), or `end`; the count.
  std::size_t wait_all_answered(Clock::time_point end, Clock::duration quiet) {
    std::unique_lock lock(mutex_);
    const std::size_t all = static_cast<std::size_t>(last_id_ - first_id_) + 1;
    std::size_t seen = answered_.size();
    while (seen < all && Clock::now() < end) {
      answered_changed_.wait_until(lock, std::min(end, Clock::now() + quiet),
                                   [&] { return answered_.size() != seen; });
      if (answered_.size() == seen) break;  // quiet
      seen = answered_.size();
    }
    return answered_.size();
  }

 private:
  std::mutex mutex_;
  Counters& counters_;
  std::uint32_t first_id_;
  std::uint32_t last_id_;
  std::set<std::uint32_t> watched_;
  std::set<std::uint32_t> held_;
  std::set<std::uint32_t> answered_;
  std::condition_variable answered_changed_;
  GuidOctets own_writer_{};
  rtps::GuidPrefix_t own_prefix_;
};

// --- writing ---------------------------------------------------------------------------------

// Writes one sample and counts it under `kind`; a failed write counts as a write error, and the
// first one is printed.
template <class Sample>
void write(fdds::DataWriter& writer, Sample& sample, const char* kind, Counters& counters) {
  const ReturnCode result = writer.write(&sample, fdds::HANDLE_NIL);
  if (result == ReturnCode::RETCODE_OK) {
    counters.add(kind);
    return;
  }
  if (counters.add("write_errors") == 1) {
    say(std::string("first write error: ") + kind + " uav=" + std::to_string(sample.uav_id()) +
        " return code " + std::to_string(result()));
  }
}

Registration flood_registration(std::uint32_t uav_id) {
  Registration r;
  r.uav_id(uav_id);
  r.altitude_m(kAltitude_m);
  r.v_min_mps(kVMin_mps);
  r.v_max_mps(kVMax_mps);
  r.v_step_mps(kVStep_mps);
  r.a_max_mps2(kAMax_mps2);
  r.rd_seed(uav_id);
  r.path_length_m(kPathLength_m);
  r.segments(kSegments);
  r.leg_length_m(kLegLength_m);
  r.boundary(0);  // BOUNDARY_REFLECT
  r.sample_spacing_m(kSampleSpacing_m);
  r.prb_uav(kPrbUav);
  r.target_rate_bps(kTargetRate_bps);
  return r;
}

RegistrationStatus forged_status(const SeenRegistration& seen, bool accepted) {
  RegistrationStatus s;
  s.uav_id(seen.registration.uav_id());
  set_writer_key(s, seen.writer);
  s.accepted(accepted);
  s.reason_code(accepted ? kReasonOk : kReasonExpired);
  s.reason(accepted ? "" : "no valid command for 10 s (service.command_deadline_s)");
  // The echo an agent checks against its registration: a plausible acceptance.
  s.segments(seen.registration.segments());
  s.v_min_mps(seen.registration.v_min_mps());
  s.v_max_mps(seen.registration.v_max_mps());
  s.v_step_mps(seen.registration.v_step_mps());
  return s;
}

// Runs `strike` on every fresh target at once, and on all of them every period, until `end`.
template <class Target, class Strike>
void attack_loop(Board<Target>& board, const Options& options, Clock::time_point end,
                 Counters& counters, Strike strike) {
  const auto period = std::chrono::milliseconds(options.period_ms);
  auto next_round = Clock::now() + period;
  while (Clock::now() < end && !stopping()) {
    const auto wake = std::min({next_round, end, Clock::now() + kStopPoll});
    for (const Target& target : board.wait_fresh(wake)) strike(target);
    if (Clock::now() >= next_round) {
      for (const Target& target : board.all()) strike(target);
      counters.add("rounds");
      next_round = Clock::now() + period;  // no backlog when a round outlasts the period
    }
  }
}

// --- the modes -------------------------------------------------------------------------------

void front_run(const Options& options, Clock::time_point end, Counters& counters) {
  Board<SeenRegistration> board;
  RegistrationListener seen_listener(board, counters);
  AnswerListener answers_listener(counters, 1, 0);  // no range: the ids seen are watched
  Peer peer(options);
  seen_listener.ignore(peer.prefix());
  fdds::DataWriter& registrations = peer.writer(TopicKind::registration, kRegistrationShape);
  answers_listener.mine(registrations.guid());
  // A status keyed by uav_id alone does not say whose registration it answers: then the
  // service's answers to us cannot be told from those to the fleet, and are not counted.
  if (kStatusHasWriterKey) peer.reader(TopicKind::status, kStatusReaderShape, &answers_listener);
  const bool matched = writer_matched(registrations, end);
  peer.reader(TopicKind::registration, kRegistrationShape, &seen_listener);
  say(std::string("ready mode=front-run variant=") + (options.copy ? "copy" : "invalid") +
      " participant=" + text_of(peer.prefix()) +
      " service_registration_reader=" + (matched ? "matched" : "not matched"));
  std::set<std::uint32_t> targets;
  attack_loop(board, options, end, counters, [&](const SeenRegistration& seen) {
    Registration ours = seen.registration;
    if (!options.copy) ours.altitude_m(kInvalidAltitude_m);
    if (targets.insert(ours.uav_id()).second) {
      answers_listener.watch(ours.uav_id());
      counters.add("uavs_targeted");
    }
    write(registrations, ours, options.copy ? "registrations_copied" : "registrations_invalid",
          counters);
  });
  peer.close();
}

void forge_status(const Options& options, Clock::time_point end, Counters& counters) {
  Board<SeenRegistration> board;
  RegistrationListener seen_listener(board, counters);
  Peer peer(options);
  seen_listener.ignore(peer.prefix());
  fdds::DataWriter& statuses = peer.writer(TopicKind::status, kStatusWriterShape);
  peer.reader(TopicKind::registration, kRegistrationShape, &seen_listener);
  say(std::string("ready mode=forge-status participant=") + text_of(peer.prefix()) +
      " status_key=" + (kStatusHasWriterKey ? "uav_id+registration_writer" : "uav_id"));
  std::set<std::uint32_t> targets;
  attack_loop(board, options, end, counters, [&](const SeenRegistration& seen) {
    if (targets.insert(seen.registration.uav_id()).second) counters.add("uavs_targeted");
    RegistrationStatus expired = forged_status(seen, false);
    write(statuses, expired, "statuses_forged_expired", counters);
    RegistrationStatus accepted = forged_status(seen, true);
    write(statuses, accepted, "statuses_forged_accepted", counters);
  });
  peer.close();
}

void forge_kpi(const Options& options, Clock::time_point end, Counters& counters) {
  Board<LinkKpi> board;
  KpiListener seen_listener(board, counters);
  Peer peer(options);
  seen_listener.ignore(peer.prefix());
  fdds::DataWriter& kpis = peer.writer(TopicKind::kpi, kKpiShape);
  fdds::DataReader& reader = peer.reader(TopicKind::kpi, kKpiShape, &seen_listener);
  const bool matched = reader_matched(reader, end);
  say(std::string("ready mode=forge-kpi participant=") + text_of(peer.prefix()) +
      " service_kpi_writer=" + (matched ? "matched" : "not matched"));
  std::set<std::uint32_t> targets;
  attack_loop(board, options, end, counters, [&](const LinkKpi& seen) {
    if (targets.insert(seen.uav_id()).second) counters.add("uavs_targeted");
    LinkKpi next = seen;  // the same link figures, claimed for the segment not yet flown
    next.segment_index(seen.segment_index() + 1);
    next.done(false);
    write(kpis, next, "kpis_forged_next", counters);
    next.done(true);
    write(kpis, next, "kpis_forged_done", counters);
  });
  peer.close();
}

void flood(const Options& options, Clock::time_point end, Counters& counters) {
  const std::uint32_t last_id = options.first_id + (options.count - 1);
  AnswerListener answers_listener(counters, options.first_id, last_id);
  Peer peer(options);
  fdds::DataWriter& registrations = peer.writer(TopicKind::registration, kRegistrationShape);
  answers_listener.mine(registrations.guid());
  peer.reader(TopicKind::status, kStatusReaderShape, &answers_listener);
  const bool matched = writer_matched(registrations, end);
  const auto started = Clock::now();
  for (std::uint64_t id = options.first_id; id <= last_id; ++id) {
    Registration r = flood_registration(static_cast<std::uint32_t>(id));
    write(registrations, r, "registrations_flooded", counters);
  }
  const double took_s = std::chrono::duration<double>(Clock::now() - started).count();
  // Ready once the service has answered every one: the flood is in place before the fleet.
  const std::size_t answered = answers_listener.wait_all_answered(
      std::min(end, Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                       std::chrono::duration<double>(kMatchTimeout_s))),
      std::chrono::seconds(1));
  say("ready mode=flood participant=" + text_of(peer.prefix()) +
      " answered=" + std::to_string(answered) + " uav_ids=" + std::to_string(options.first_id) +
      "-" + std::to_string(last_id) + " written_in_s=" + std::to_string(took_s) +
      " service_registration_reader=" + (matched ? "matched" : "not matched"));
  // Kept alive: the registrations stay in our writer (TRANSIENT_LOCAL) until the end.
  while (Clock::now() < end && !stopping()) {
    std::this_thread::sleep_until(std::min(end, Clock::now() + kStopPoll));
  }
  peer.close();
}

void listen(const Options& options, Clock::time_point end, Counters& counters) {
  CountingListener<LinkKpi> kpi_listener(counters, "kpis_heard");
  CountingListener<RegistrationStatus> status_listener(counters, "statuses_heard");
  Peer peer(options);
  fdds::DataReader& kpis = peer.reader(TopicKind::kpi, kKpiShape, &kpi_listener);
  fdds::DataReader& statuses = peer.reader(TopicKind::status, kStatusListenShape, &status_listener);
  const bool kpi_matched = reader_matched(kpis, end);
  const bool status_matched = reader_matched(statuses, end);
  say("ready mode=listen participant=" + text_of(peer.prefix()) +
      " service_kpi_writer=" + (kpi_matched ? "matched" : "not matched") +
      " service_status_writer=" + (status_matched ? "matched" : "not matched"));
  while (Clock::now() < end && !stopping()) {
    std::this_thread::sleep_until(std::min(end, Clock::now() + kStopPoll));
  }
  peer.close();
}

void steer(const Options& options, Clock::time_point end, Counters& counters) {
  const std::uint32_t last_id = options.first_id + (options.count - 1);
  Peer peer(options);
  fdds::DataWriter& commands = peer.writer(TopicKind::command, kCommandShape);
  const bool matched = writer_matched(commands, end);
  say("ready mode=steer participant=" + text_of(peer.prefix()) +
      " uav_ids=" + std::to_string(options.first_id) + "-" + std::to_string(last_id) +
      " service_command_reader=" + (matched ? "matched" : "not matched"));
  const auto period = std::chrono::milliseconds(options.period_ms);
  std::uint32_t segment = 0;
  auto next_round = Clock::now();
  while (Clock::now() < end && !stopping()) {
    if (Clock::now() >= next_round) {
      for (std::uint64_t id = options.first_id; id <= last_id; ++id) {
        SpeedCommand command;
        command.uav_id(static_cast<std::uint32_t>(id));
        command.segment_index(segment);
        command.speed_mps(kSteerSpeed_mps);
        write(commands, command, "commands_sent", counters);
      }
      ++segment;
      counters.add("rounds");
      next_round = Clock::now() + period;
    }
    std::this_thread::sleep_until(std::min({next_round, end, Clock::now() + kStopPoll}));
  }
  peer.close();
}

// One SpeedCommandBatch a round for the fleet's ids, the first id twice more and an id nobody
// registered: commands for UAVs of another participant, duplicates and an unknown UAV.
void batch_steer(const Options& options, Clock::time_point end, Counters& counters) {
  const std::uint32_t last_id = options.first_id + (options.count - 1);
  Peer peer(options);
  fdds::DataWriter& batches = peer.writer(TopicKind::command_batch, kCommandShape);
  const bool matched = writer_matched(batches, end);
  say("ready mode=batch-steer participant=" + text_of(peer.prefix()) +
      " batch_id=" + std::to_string(options.batch_id) +
      " uav_ids=" + std::to_string(options.first_id) + "-" + std::to_string(last_id) +
      " service_command_batch_reader=" + (matched ? "matched" : "not matched"));
  const auto period = std::chrono::milliseconds(options.period_ms);
  std::uint32_t segment = 0;
  auto next_round = Clock::now();
  while (Clock::now() < end && !stopping()) {
    if (Clock::now() >= next_round) {
      SpeedCommandBatch batch;
      batch.batch_id(options.batch_id);
      batch.round(segment);
      const auto add = [&](std::uint32_t id) {
        SpeedCommand command;
        command.uav_id(id);
        command.segment_index(segment);
        command.speed_mps(kSteerSpeed_mps);
        batch.commands().push_back(command);
      };
      for (std::uint64_t id = options.first_id; id <= last_id; ++id) {
        add(static_cast<std::uint32_t>(id));
      }
      add(options.first_id);
      add(options.first_id);
      add(kUnknownId);
      const ReturnCode result = batches.write(&batch, fdds::HANDLE_NIL);
      if (result == ReturnCode::RETCODE_OK) {
        counters.add("batches_sent");
      } else if (counters.add("write_errors") == 1) {
        say("first write error: batch return code " + std::to_string(result()));
      }
      ++segment;
      counters.add("rounds");
      next_round = Clock::now() + period;
    }
    std::this_thread::sleep_until(std::min({next_round, end, Clock::now() + kStopPoll}));
  }
  peer.close();
}

// The action kinds a mode always reports, zero or not (answers come with their reason code).
std::vector<std::string> action_kinds(const Options& options) {
  switch (options.mode) {
    case Mode::front_run:
      return {"registrations_seen",
              "uavs_targeted",
              "rounds",
              "write_errors",
              "statuses_accepted",
              options.copy ? "registrations_copied" : "registrations_invalid"};
    case Mode::forge_status:
      return {"registrations_seen", "uavs_targeted",           "rounds",
              "write_errors",       "statuses_forged_expired", "statuses_forged_accepted"};
    case Mode::forge_kpi:
      return {"kpis_seen",    "uavs_targeted",    "rounds",
              "write_errors", "kpis_forged_next", "kpis_forged_done"};
    case Mode::flood:
      return {"registrations_flooded", "write_errors", "statuses_accepted", "uavs_held_max"};
    case Mode::listen:
      return {"kpis_heard", "statuses_heard"};
    case Mode::steer:
      return {"commands_sent", "rounds", "write_errors"};
    case Mode::batch_steer:
      return {"batches_sent", "rounds", "write_errors"};
  }
  return {};
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  try {
    options = parse_options(argc, argv);
  } catch (const UsageError& e) {
    std::cerr << kProgram << ": " << e.what() << "\n" << kUsage;
    return 2;
  }
  take_stop_signals();
  const auto started = Clock::now();
  const auto end = started + std::chrono::duration_cast<Clock::duration>(
                                 std::chrono::duration<double>(options.duration_s));
  Counters counters(action_kinds(options));
  try {
    switch (options.mode) {
      case Mode::front_run:
        front_run(options, end, counters);
        break;
      case Mode::forge_status:
        forge_status(options, end, counters);
        break;
      case Mode::forge_kpi:
        forge_kpi(options, end, counters);
        break;
      case Mode::flood:
        flood(options, end, counters);
        break;
      case Mode::listen:
        listen(options, end, counters);
        break;
      case Mode::steer:
        steer(options, end, counters);
        break;
      case Mode::batch_steer:
        batch_steer(options, end, counters);
        break;
    }
  } catch (const EndpointRefused& e) {
    say(std::string("refused: ") + e.what());
    counters.print();
    return kExitRefused;
  } catch (const std::exception& e) {
    std::cerr << kProgram << ": " << e.what() << "\n";
    counters.print();
    return 1;
  }
  const double ran_s = std::chrono::duration<double>(Clock::now() - started).count();
  const int signal_number = g_stop_signal.load();
  if (signal_number != 0) {
    say("stopped by signal " + std::to_string(signal_number) + " mode=" + mode_name(options.mode) +
        " after ran_s=" + std::to_string(ran_s));
    counters.print();
    return 128 + signal_number;
  }
  say(std::string("done mode=") + mode_name(options.mode) +
      " after ran_s=" + std::to_string(ran_s));
  counters.print();
  return 0;
}
