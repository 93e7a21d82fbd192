// skylink-agent-filter-bench: how an agent process should take only its own UAVs' KPIs
// (docs/dds.md, "Filtering choice"). An echo service runs in a child process: it writes a
// LinkKpi for every UAV and, for each SpeedCommand that comes back, the next one; the agent
// process answers every KPI with a command. Measured: round trip (KPI written -> its command
// read, at the service), round trips per second, and CPU per round trip of each process.
//
//   --mode b    one reader per process with the Skylink uav_id filter class ("1-100"),
//               dispatch by uav_id
//   --mode bsql the same with the DDS-SQL filter "uav_id >= %0 AND uav_id <= %1"
//   --mode a    one ContentFilteredTopic reader per UAV ("uav_id = %0"); the service's writer
//               filters for all of them (kpi_filtered_readers_max = uavs)
//   --mode a32  the same at Fast DDS's default of 32 writer-side filter slots
#include <spdlog/spdlog.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "skylink/dds/domain_id.hpp"
#include "skylink/dds/participant.hpp"
#include "skylink/dds/topic_traits.hpp"
#include "skylink/dds/uav_id_filter.hpp"

namespace {

namespace fdds = eprosima::fastdds::dds;
namespace sd = skylink::dds;
using Clock = std::chrono::steady_clock;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

constexpr auto kWaitLimit = std::chrono::seconds(120);

struct Options {
  std::uint32_t uavs = 100;
  std::uint32_t rounds = 200;
  std::string mode = "b";
  std::uint32_t domain = 0;
  bool domain_given = false;
  bool sync_commands = false;  // the agents' command writer SYNCHRONOUS instead of the profile's
};

double cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
}

// A counter with a bounded wait, shared by the listeners and the main thread.
struct Gate {
  std::mutex mutex;
  std::condition_variable cv;
  std::size_t count = 0;
  void add(std::ptrdiff_t n) {
    {
      const std::lock_guard lock(mutex);
      count = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(count) + n);
    }
    cv.notify_all();
  }
  bool wait_at_least(std::size_t n) {
    std::unique_lock lock(mutex);
    return cv.wait_for(lock, kWaitLimit, [&] { return count >= n; });
  }
};

sd::ParticipantConfig bench_participant(const Options& o, const char* name, pid_t parent) {
  sd::ParticipantConfig c;
  c.domain_id = o.domain;
  c.name = name;
  c.partition = "skylink_filter_bench_" + std::to_string(parent);
  return c;
}

// --- the echo service (child process) ------------------------------------------------------

struct ServiceResult {
  double elapsed_s = 0.0, cpu_s = 0.0, p50_us = 0.0, p99_us = 0.0;
  std::size_t round_trips = 0;
};

struct EchoService : fdds::DataReaderListener, fdds::DataWriterListener {
  EchoService(const Options& o, std::size_t first) : options(o), first_uav(first) {
    sent_at.resize(o.uavs);
    latencies_us.reserve(static_cast<std::size_t>(o.uavs) * o.rounds);
  }
  void write_kpi(std::uint32_t uav, std::uint32_t segment) {
    skylink::msg::LinkKpi kpi;
    kpi.uav_id(uav);
    kpi.segment_index(segment);
    kpi.next_v_lo_mps(1.0);
    kpi.next_v_hi_mps(30.0);
    sent_at[uav - first_uav] = Clock::now();
    if (writer->write(&kpi, fdds::HANDLE_NIL) != ReturnCode::RETCODE_OK) failed = true;
  }
  void on_data_available(fdds::DataReader* reader) override {
    skylink::msg::SpeedCommand command;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&command, &info) == ReturnCode::RETCODE_OK) {
      if (!info.valid_data) continue;
      const auto now = Clock::now();
      const std::size_t i = command.uav_id() - first_uav;
      latencies_us.push_back(std::chrono::duration<double, std::micro>(now - sent_at[i]).count());
      if (command.segment_index() < options.rounds) {
        write_kpi(command.uav_id(), command.segment_index());
      } else {
        finished.add(1);
      }
    }
  }
  void on_subscription_matched(fdds::DataReader*,
                               const fdds::SubscriptionMatchedStatus& s) override {
    command_writers.add(s.current_count_change);
  }
  void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& s) override {
    kpi_readers.add(s.current_count_change);
  }

  const Options& options;
  std::size_t first_uav;
  fdds::DataWriter* writer = nullptr;
  std::vector<Clock::time_point> sent_at;  // per UAV; one KPI in flight each
  std::vector<double> latencies_us;        // only the reader's listener thread appends
  std::atomic<bool> failed{false};
  Gate finished, command_writers, kpi_readers;
};

int run_service(const Options& o, pid_t parent, int result_fd) {
  const bool per_uav = o.mode == "a" || o.mode == "a32";
  sd::ParticipantConfig config = bench_participant(o, "bench_service", parent);
  if (o.mode == "a") config.overrides.kpi_filtered_readers_max = o.uavs;
  sd::Participant participant(config);
  EchoService service(o, 1);
  sd::ReaderOptions ro;
  ro.listener = &service;
  participant.create_reader(sd::TopicId::speed_command, ro);
  sd::WriterOptions wo;
  wo.listener = &service;
  service.writer = &participant.create_writer(sd::TopicId::link_kpi, wo);
  if (!service.kpi_readers.wait_at_least(per_uav ? o.uavs : 1) ||
      !service.command_writers.wait_at_least(1)) {
    std::fprintf(stderr, "service: discovery timed out\n");
    return 1;
  }
  const double cpu0 = cpu_s();
  const auto t0 = Clock::now();
  for (std::uint32_t u = 1; u <= o.uavs; ++u) service.write_kpi(u, 0);
  if (!service.finished.wait_at_least(o.uavs) || service.failed) {
    std::fprintf(stderr, "service: round trips timed out or a write failed\n");
    return 1;
  }
  ServiceResult r;
  r.elapsed_s = std::chrono::duration<double>(Clock::now() - t0).count();
  r.cpu_s = cpu_s() - cpu0;
  r.round_trips = service.latencies_us.size();
  std::sort(service.latencies_us.begin(), service.latencies_us.end());
  r.p50_us = service.latencies_us[r.round_trips / 2];
  r.p99_us = service.latencies_us[std::min(r.round_trips - 1, r.round_trips * 99 / 100)];
  if (write(result_fd, &r, sizeof r) != static_cast<ssize_t>(sizeof r)) return 1;
  return 0;
}

// --- the agent process (parent) ------------------------------------------------------------

struct AgentSide : fdds::DataReaderListener {
  void on_data_available(fdds::DataReader* reader) override {
    skylink::msg::LinkKpi kpi;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&kpi, &info) == ReturnCode::RETCODE_OK) {
      if (!info.valid_data) continue;
      // Option B dispatches by uav_id; option A's reader already names its UAV, but the
      // lookup is kept so that both do the same work per sample.
      if (owned.find(kpi.uav_id()) == owned.end()) {
        ++foreign;
        continue;
      }
      skylink::msg::SpeedCommand command;
      command.uav_id(kpi.uav_id());
      command.segment_index(kpi.segment_index() + 1);
      command.speed_mps(10.0);
      if (writer->write(&command, fdds::HANDLE_NIL) != ReturnCode::RETCODE_OK) failed = true;
      received.add(1);
    }
  }
  void on_subscription_matched(fdds::DataReader*,
                               const fdds::SubscriptionMatchedStatus& s) override {
    matched.add(s.current_count_change);
  }
  std::unordered_map<std::uint32_t, std::size_t> owned;
  fdds::DataWriter* writer = nullptr;
  std::atomic<std::uint64_t> foreign{0};
  std::atomic<bool> failed{false};
  Gate received, matched;
};

int run_agents(const Options& o, pid_t parent, pid_t child, int result_fd) {
  const bool per_uav = o.mode == "a" || o.mode == "a32";
  sd::Participant participant(bench_participant(o, "bench_agent", parent));
  AgentSide side;
  for (std::uint32_t u = 1; u <= o.uavs; ++u) side.owned.emplace(u, u - 1);
  sd::WriterOptions wo;
  if (o.sync_commands) {
    wo.edit_qos = [](fdds::DataWriterQos& qos) {
      qos.publish_mode().kind = fdds::SYNCHRONOUS_PUBLISH_MODE;
    };
  }
  side.writer = &participant.create_writer(sd::TopicId::speed_command, wo);
  const double cpu_setup0 = cpu_s();
  if (per_uav) {
    for (std::uint32_t u = 1; u <= o.uavs; ++u) {
      auto& topic = participant.create_filtered_topic(sd::TopicId::link_kpi,
                                                      "skylink/link_kpi/uav_" + std::to_string(u),
                                                      "uav_id = %0", {std::to_string(u)});
      sd::ReaderOptions ro;
      ro.listener = &side;
      ro.filtered_topic = &topic;
      participant.create_reader(sd::TopicId::link_kpi, ro);
    }
  } else {
    const std::string last = std::to_string(o.uavs);
    auto& topic =
        o.mode == "bsql"
            ? participant.create_filtered_topic(sd::TopicId::link_kpi, "skylink/link_kpi/agent",
                                                "uav_id >= %0 AND uav_id <= %1", {"1", last})
            : participant.create_filtered_topic(sd::TopicId::link_kpi, "skylink/link_kpi/agent",
                                                sd::kUavIdFilterExpression, {"1-" + last},
                                                sd::kUavIdFilterClass);
    sd::ReaderOptions ro;
    ro.listener = &side;
    ro.filtered_topic = &topic;
    participant.create_reader(sd::TopicId::link_kpi, ro);
  }
  const double setup_cpu_s = cpu_s() - cpu_setup0;
  if (!side.matched.wait_at_least(per_uav ? o.uavs : 1)) {
    std::fprintf(stderr, "agents: discovery timed out\n");
    return 1;
  }
  const double cpu0 = cpu_s();
  const std::size_t expected = static_cast<std::size_t>(o.uavs) * o.rounds;
  const bool all = side.received.wait_at_least(expected);
  const double agent_cpu_s = cpu_s() - cpu0;

  ServiceResult r;
  const bool got = read(result_fd, &r, sizeof r) == static_cast<ssize_t>(sizeof r);
  int status = 0;
  waitpid(child, &status, 0);
  if (!all || !got || side.failed || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "bench failed (agent saw %zu of %zu KPIs)\n", side.received.count,
                 expected);
    return 1;
  }
  const double rt = static_cast<double>(r.round_trips);
  std::printf(
      "mode=%s%s uavs=%u rounds=%u round_trips=%zu elapsed_s=%.3f rt_per_s=%.0f p50_us=%.1f "
      "p99_us=%.1f service_cpu_us_per_rt=%.2f agent_cpu_us_per_rt=%.2f agent_setup_cpu_ms=%.1f "
      "foreign=%llu\n",
      o.mode.c_str(), o.sync_commands ? " sync_commands" : "", o.uavs, o.rounds, r.round_trips,
      r.elapsed_s, rt / r.elapsed_s, r.p50_us, r.p99_us, r.cpu_s / rt * 1e6, agent_cpu_s / rt * 1e6,
      setup_cpu_s * 1e3, static_cast<unsigned long long>(side.foreign.load()));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"skylink-agent-filter-bench: per-UAV content filters against one per process"};
  Options o;
  app.add_option("--uavs", o.uavs, "UAVs in the agent process")->check(CLI::Range(1u, 10000u));
  app.add_option("--rounds", o.rounds, "Round trips per UAV")->check(CLI::Range(1u, 1000000u));
  app.add_option("--mode", o.mode, "b | bsql | a | a32")
      ->check(CLI::IsMember({"a", "a32", "b", "bsql"}));
  app.add_option("--domain", o.domain, "DDS domain (default: derived from the pid)")
      ->each([&](const std::string&) { o.domain_given = true; });
  app.add_flag("--sync-commands", o.sync_commands,
               "Agents write commands synchronously (the profile: asynchronous)");
  CLI11_PARSE(app, argc, argv);
  if (!o.domain_given) o.domain = sd::domain_id_for_this_process();

  // Fork before any DDS entity exists: each process builds its own participant.
  int fds[2];
  if (pipe(fds) != 0) return 1;
  const pid_t parent = getpid();
  const pid_t child = fork();
  if (child < 0) return 1;
  try {
    if (child == 0) {
      close(fds[0]);
      std::_Exit(run_service(o, parent, fds[1]));
    }
    close(fds[1]);
    return run_agents(o, parent, child, fds[0]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", child == 0 ? "service" : "agents", e.what());
    if (child == 0) std::_Exit(1);
    return 1;
  }
}
