#include "dds_ceiling_service.hpp"

#include <fmt/format.h>

#include <atomic>
#include <cstdio>
#include <deque>
#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/core/status/SampleRejectedStatus.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <functional>
#include <memory>
#include <thread>

#include "dds_ceiling_run.hpp"
#include "skylink/dds/return_code.hpp"
#include "skylink/dds/take_all.hpp"
#include "skylink/dds/topic_traits.hpp"

namespace skylink::ceiling {

namespace {

namespace fdds = eprosima::fastdds::dds;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

// skylink-netsvc's endpoints hold an instance per UAV it knows, finished ones lingering:
// twice the live fleet (network_service.cpp, kInstanceHeadroom).
constexpr std::uint32_t kInstanceHeadroom = 2;
// After the agents' timeout the coordinator still needs a moment to send the stop signal.
constexpr auto kStopSlack = std::chrono::seconds(30);

// Cheap, deterministic, and the full fixed-size sample: every field is on the wire anyway.
msg::LinkKpi make_kpi(std::uint32_t uav_id, std::uint32_t segment, std::uint32_t segments) {
  msg::LinkKpi k;
  k.uav_id(uav_id);
  k.segment_index(segment);
  k.x_m(50.0 * segment);
  k.y_m(static_cast<double>(uav_id % 1000));
  k.z_m(100.0);
  k.serving_cell(static_cast<std::int32_t>(uav_id % 57));
  k.mean_sinr_dB(3.0);
  k.mean_rate_bps(1e6);
  k.rho_d(0.0);
  k.ho_count_segment(0);
  k.ho_count_total(0);
  k.mean_power_W(200.0);
  k.energy_J(500.0);
  k.duration_s(2.5);
  k.distance_m(50.0);
  const bool done = segment + 1 >= segments;
  k.next_v_lo_mps(done ? 0.0 : 5.0);
  k.next_v_hi_mps(done ? 0.0 : 30.0);
  k.done(done);
  return k;
}

// One worker thread fed by a FIFO queue, as skylink-netsvc's WorkerPool with one thread: a
// task per command, one notify per post.
class OneWorker {
 public:
  using Task = std::function<void()>;
  OneWorker() : thread_([this] { run(); }) {}
  ~OneWorker() { stop(); }
  OneWorker(const OneWorker&) = delete;
  OneWorker& operator=(const OneWorker&) = delete;

  void post(Task task) {
    {
      const std::lock_guard lock(mutex_);
      if (stopping_) return;
      tasks_.push_back(std::move(task));
    }
    cv_.notify_one();
  }
  // Runs what is queued, then joins. Idempotent.
  void stop() {
    {
      const std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    cv_.notify_all();
    if (thread_.joinable()) thread_.join();
  }

 private:
  void run() {
    for (;;) {
      Task task;
      {
        std::unique_lock lock(mutex_);
        cv_.wait(lock, [this] { return stopping_ || !tasks_.empty(); });
        if (tasks_.empty()) return;
        task = std::move(tasks_.front());
        tasks_.pop_front();
      }
      task();
    }
  }

  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Task> tasks_;
  bool stopping_ = false;
  std::thread thread_;  // last: starts once the rest exists
};

struct Counters {
  std::atomic<std::uint64_t> commands{0}, kpis{0}, write_failures{0}, rejected{0}, lost{0};
};

class CommandListener final : public fdds::DataReaderListener {
 public:
  explicit CommandListener(std::function<void(const msg::SpeedCommand&)> on_command)
      : on_command_(std::move(on_command)) {}

  void on_data_available(fdds::DataReader* reader) override {
    dds::take_all<msg::SpeedCommand>(
        *reader, [this](const msg::SpeedCommand& command, const fdds::SampleInfo& info) {
          if (info.valid_data) on_command_(command);
        });
  }
  void on_subscription_matched(fdds::DataReader*,
                               const fdds::SubscriptionMatchedStatus& status) override {
    writers.add(status.current_count_change);
  }
  void on_sample_rejected(fdds::DataReader*, const fdds::SampleRejectedStatus& status) override {
    rejected = static_cast<std::uint64_t>(status.total_count);
    last_rejected_reason = static_cast<int>(status.last_reason);
  }
  void on_sample_lost(fdds::DataReader*, const fdds::SampleLostStatus& status) override {
    lost = static_cast<std::uint64_t>(status.total_count);
  }

  Gate writers;
  std::atomic<std::uint64_t> rejected{0}, lost{0};
  // SampleRejectedStatusKind: 1 instances, 2 samples, 3 samples per instance limit.
  std::atomic<int> last_rejected_reason{0};

 private:
  std::function<void(const msg::SpeedCommand&)> on_command_;
};

class KpiMatches final : public fdds::DataWriterListener {
 public:
  void on_publication_matched(fdds::DataWriter*,
                              const fdds::PublicationMatchedStatus& status) override {
    readers.add(status.current_count_change);
  }
  Gate readers;
};

}  // namespace

int run_service(const CeilingOptions& o) {
  block_signals({kStopSignal, SIGINT});
  const auto limit = std::chrono::duration<double>(o.timeout_s);
  dds::ParticipantConfig config = child_participant(o, "skylink-dds-ceiling-service");
  config.overrides.fleet_size = static_cast<std::int32_t>(kInstanceHeadroom * o.uavs);
  auto participant = std::make_unique<dds::Participant>(config);

  Counters counters;
  KpiMatches kpi_matches;
  dds::WriterOptions writer_options;
  writer_options.listener = &kpi_matches;
  writer_options.mask = fdds::StatusMask::publication_matched();
  fdds::DataWriter& writer = participant->create_writer(dds::TopicId::link_kpi, writer_options);

  const auto write_kpi = [&](std::uint32_t uav_id, std::uint32_t segment) {
    msg::LinkKpi kpi = make_kpi(uav_id, segment, o.segments);
    const ReturnCode rc = writer.write(&kpi, fdds::HANDLE_NIL);
    if (rc == ReturnCode::RETCODE_OK) {
      ++counters.kpis;
    } else if (counters.write_failures++ == 0) {
      std::fprintf(stderr, "service: uav=%u segment=%u: write link_kpi failed: %s\n", uav_id,
                   segment, dds::return_code_name(rc));
    }
  };
  std::unique_ptr<OneWorker> worker;
  if (o.service_thread) worker = std::make_unique<OneWorker>();
  CommandListener commands([&](const msg::SpeedCommand& c) {
    ++counters.commands;
    const std::uint32_t uav_id = c.uav_id();
    const std::uint32_t segment = c.segment_index();
    if (worker) {
      worker->post([&write_kpi, uav_id, segment] { write_kpi(uav_id, segment); });
    } else {
      write_kpi(uav_id, segment);
    }
  });
  // skylink-netsvc's command reader: data, matches, rejections and losses.
  dds::ReaderOptions reader_options;
  reader_options.listener = &commands;
  reader_options.mask = fdds::StatusMask::data_available();
  reader_options.mask << fdds::StatusMask::subscription_matched()
                      << fdds::StatusMask::sample_rejected() << fdds::StatusMask::sample_lost();
  fdds::DataReader& reader =
      participant->create_reader(dds::TopicId::speed_command, reader_options);
  const double cpu_created_s = process_cpu_s();

  const auto procs = static_cast<std::int64_t>(o.procs);
  if (!kpi_matches.readers.wait_at_least(procs, limit) ||
      !commands.writers.wait_at_least(procs, limit)) {
    std::fprintf(stderr,
                 "service: within --timeout-s %g s matched %lld of %u link_kpi readers and %lld "
                 "of %u speed_command writers\n",
                 o.timeout_s, static_cast<long long>(kpi_matches.readers.count()), o.procs,
                 static_cast<long long>(commands.writers.count()), o.procs);
    return kExitCannotRun;
  }
  const double cpu_ready_s = process_cpu_s();
  write_file_atomically(ready_path(o.run_dir, "service"), "matched\n");

  const int sig = wait_signal({kStopSignal, SIGINT}, limit + kStopSlack);
  const double cpu_end_s = process_cpu_s();
  // Reverse order: no listener runs once its reader is gone, then the queue drains.
  participant->delete_reader(reader);
  if (worker) worker->stop();

  nlohmann::json j;
  j["commands"] = counters.commands.load();
  j["kpis_written"] = counters.kpis.load();
  j["write_failures"] = counters.write_failures.load();
  j["commands_rejected"] = commands.rejected.load();
  j["commands_rejected_last_reason"] = commands.last_rejected_reason.load();
  j["commands_lost"] = commands.lost.load();
  j["cpu_steady_s"] = cpu_end_s - cpu_ready_s;
  j["cpu_process_s"] = cpu_end_s - cpu_created_s;
  j["stopped_by_signal"] = sig != 0;
  write_file_atomically(result_path(o.run_dir, "service"), j.dump(2) + "\n");
  participant.reset();
  if (sig == 0) {
    std::fprintf(stderr, "service: no stop signal within --timeout-s %g s + %lld s\n", o.timeout_s,
                 static_cast<long long>(kStopSlack.count()));
    return kExitCannotRun;
  }
  return kExitPass;
}

}  // namespace skylink::ceiling
