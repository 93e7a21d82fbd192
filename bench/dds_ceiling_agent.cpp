#include "dds_ceiling_agent.hpp"

#include <fmt/format.h>

#include <atomic>
#include <cstdio>
#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

#include "dds_ceiling_latency.hpp"
#include "dds_ceiling_run.hpp"
#include "skylink/dds/kpi_translation.hpp"
#include "skylink/dds/return_code.hpp"
#include "skylink/dds/take_all.hpp"
#include "skylink/dds/topic_traits.hpp"
#include "skylink/dds/uav_id_filter.hpp"

namespace skylink::ceiling {

namespace {

namespace fdds = eprosima::fastdds::dds;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

// skylink_qos.xml sizes every agent endpoint for 10,000 UAVs; a larger share of this process
// gets the fleet-size override instead of refused writes.
constexpr std::uint32_t kProfileFleetSize = 10'000;
// The UAVs named in a result, at most; the counts are complete.
constexpr std::size_t kMaxNamed = 20;
constexpr double kCommandSpeed_mps = 10.0;

struct Slot {
  std::mutex mutex;  // the KPI listener and the start loop take it
  std::uint32_t next_segment = 0;
  bool done = false;
  Clock::time_point queued{};   // the command of next_segment went to the sender
  Clock::time_point done_at{};  // the last KPI taken
};

// CommandOutbox's shape: the listener queues, one sender thread writes in batches.
class CommandSender {
 public:
  explicit CommandSender(std::function<void(const msg::SpeedCommand&)> send)
      : send_(std::move(send)), thread_([this] { run(); }) {}
  ~CommandSender() { stop(); }
  CommandSender(const CommandSender&) = delete;
  CommandSender& operator=(const CommandSender&) = delete;

  void post(msg::SpeedCommand command) {
    {
      const std::lock_guard lock(mutex_);
      if (stopping_) return;
      queue_.push_back(std::move(command));
    }
    cv_.notify_one();
  }
  void stop() {
    {
      const std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    cv_.notify_one();
    if (thread_.joinable()) thread_.join();
  }

 private:
  void run() {
    std::vector<msg::SpeedCommand> batch;
    for (;;) {
      {
        std::unique_lock lock(mutex_);
        cv_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
        if (queue_.empty()) return;
        batch.swap(queue_);
      }
      for (const msg::SpeedCommand& command : batch) send_(command);
      batch.clear();
    }
  }

  std::function<void(const msg::SpeedCommand&)> send_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<msg::SpeedCommand> queue_;
  bool stopping_ = false;
  std::thread thread_;  // last: starts once the rest exists
};

// Every UAV of the process and what it has heard; the KPI listener's side of the loop.
class Fleet {
 public:
  Fleet(const CeilingOptions& o, UavSpan span)
      : segments_(o.segments), span_(span), slots_(std::make_unique<Slot[]>(span.size())) {}

  UavSpan span() const { return span_; }
  Slot& slot(std::uint32_t uav_id) { return slots_[uav_id - span_.first]; }
  void set_sender(CommandSender* sender) { sender_ = sender; }

  // Queues segment 0 of every UAV at once.
  void start() {
    for (std::uint32_t id = span_.first; id <= span_.last; ++id) {
      {
        Slot& s = slot(id);
        const std::lock_guard lock(s.mutex);
        s.queued = Clock::now();
      }
      sender_->post(dds::make_speed_command(id, 0, kCommandSpeed_mps));
    }
  }

  void on_kpi(const msg::LinkKpi& kpi) {
    const std::uint32_t id = kpi.uav_id();
    if (id < span_.first || id > span_.last) {
      ++foreign;  // the filter lets none through; counted in case it does
      return;
    }
    Slot& s = slot(id);
    std::optional<msg::SpeedCommand> next;
    bool finished = false;
    {
      const std::lock_guard lock(s.mutex);
      const auto now = Clock::now();
      const std::uint32_t segment = kpi.segment_index();
      if (s.done || segment < s.next_segment) {
        note(duplicates, fmt::format("uav={}: KPI of segment {} again", id, segment));
        return;
      }
      if (segment > s.next_segment) {
        note(out_of_order, fmt::format("uav={}: KPI of segment {} while waiting for segment {}", id,
                                       segment, s.next_segment));
        return;
      }
      loops.add(now - s.queued);
      ++kpis;
      ++s.next_segment;
      const bool last = s.next_segment >= segments_;
      if (kpi.done() != last) {
        note(wrong_done, fmt::format("uav={}: KPI of segment {} says done={}", id, segment,
                                     kpi.done() ? "true" : "false"));
      }
      if (last) {
        s.done = true;
        s.done_at = now;
        finished = true;
      } else {
        s.queued = now;
        next = dds::make_speed_command(id, s.next_segment, kCommandSpeed_mps);
      }
    }
    // Outside the slot's lock, as FleetAgent::Impl::complete posts.
    if (next) sender_->post(*next);
    if (finished) done.add(1);
  }

  // The UAVs that did not finish, named (at most kMaxNamed), after the anomalies.
  nlohmann::json problems() {
    std::vector<std::string> named;
    {
      const std::lock_guard lock(notes_mutex_);
      named = notes_;
    }
    std::uint64_t unfinished = 0;
    for (std::uint32_t id = span_.first; id <= span_.last; ++id) {
      Slot& s = slot(id);
      const std::lock_guard lock(s.mutex);
      if (s.done) continue;
      ++unfinished;
      if (named.size() < kMaxNamed) {
        named.push_back(fmt::format("uav={}: got {} of {} KPIs, lost the KPI of segment {}", id,
                                    s.next_segment, segments_, s.next_segment));
      }
    }
    return {{"unfinished", unfinished}, {"named", named}};
  }

  Clock::time_point last_done() {
    Clock::time_point last{};
    for (std::uint32_t id = span_.first; id <= span_.last; ++id) {
      Slot& s = slot(id);
      const std::lock_guard lock(s.mutex);
      if (s.done && s.done_at > last) last = s.done_at;
    }
    return last;
  }

  LatencyHistogram loops;
  std::atomic<std::uint64_t> kpis{0}, duplicates{0}, out_of_order{0}, wrong_done{0}, foreign{0};
  Gate done;

 private:
  void note(std::atomic<std::uint64_t>& counter, std::string text) {
    ++counter;
    const std::lock_guard lock(notes_mutex_);
    if (notes_.size() < kMaxNamed) notes_.push_back(std::move(text));
  }

  std::uint32_t segments_;
  UavSpan span_;
  std::unique_ptr<Slot[]> slots_;
  CommandSender* sender_ = nullptr;
  std::mutex notes_mutex_;
  std::vector<std::string> notes_;
};

struct KpiListener final : fdds::DataReaderListener {
  explicit KpiListener(Fleet& f) : fleet(f) {}
  void on_data_available(fdds::DataReader* reader) override {
    dds::take_all<msg::LinkKpi>(*reader,
                                [this](const msg::LinkKpi& kpi, const fdds::SampleInfo& info) {
                                  if (info.valid_data)
                                    fleet.on_kpi(kpi);  // disposals carry no data, as in take_kpis
                                });
  }
  void on_subscription_matched(fdds::DataReader*,
                               const fdds::SubscriptionMatchedStatus& status) override {
    writers.add(status.current_count_change);
  }
  Fleet& fleet;
  Gate writers;
};

struct CommandMatches final : fdds::DataWriterListener {
  void on_publication_matched(fdds::DataWriter*,
                              const fdds::PublicationMatchedStatus& status) override {
    readers.add(status.current_count_change);
  }
  Gate readers;
};

}  // namespace

int run_agent(const CeilingOptions& o) {
  block_signals({kStartSignal});
  const auto limit = std::chrono::duration<double>(o.timeout_s);
  const UavSpan span = agent_span(o, o.index);
  const std::string name = child_name(Role::agent, o.index);

  Fleet fleet(o, span);
  KpiListener kpi_listener(fleet);
  CommandMatches command_matches;
  std::atomic<std::uint64_t> write_failures{0};
  fdds::DataWriter* command_writer = nullptr;
  dds::ParticipantConfig config = child_participant(o, "skylink-dds-ceiling-" + name);
  if (span.size() > kProfileFleetSize) {
    config.overrides.fleet_size = static_cast<std::int32_t>(span.size());
  }
  // Declared after what its entities' listeners use: destroyed first.
  auto participant = std::make_unique<dds::Participant>(config);
  // The agent's KPI filter for a contiguous range: one parameter "first-last" (uav_filter.cpp).
  auto& kpi_topic = participant->create_filtered_topic(
      dds::TopicId::link_kpi, std::string(dds::kLinkKpiTopic) + "/agent",
      dds::kUavIdFilterExpression, {dds::format_uav_id_range({span.first, span.last})},
      dds::kUavIdFilterClass);
  dds::ReaderOptions kpi_options;
  kpi_options.listener = &kpi_listener;
  kpi_options.filtered_topic = &kpi_topic;
  fdds::DataReader& kpi_reader = participant->create_reader(dds::TopicId::link_kpi, kpi_options);
  dds::WriterOptions command_options;
  command_options.listener = &command_matches;
  command_options.mask = fdds::StatusMask::publication_matched();
  command_writer = &participant->create_writer(dds::TopicId::speed_command, command_options);
  CommandSender sender([&](const msg::SpeedCommand& c) {
    // write() takes a non-const pointer but only reads the sample.
    const ReturnCode rc =
        command_writer->write(const_cast<msg::SpeedCommand*>(&c), fdds::HANDLE_NIL);
    if (rc != ReturnCode::RETCODE_OK && write_failures++ == 0) {
      std::fprintf(stderr, "%s: uav=%u segment=%u: write speed_command failed: %s\n", name.c_str(),
                   c.uav_id(), c.segment_index(), dds::return_code_name(rc));
    }
  });
  fleet.set_sender(&sender);

  if (!kpi_listener.writers.wait_at_least(1, limit) ||
      !command_matches.readers.wait_at_least(1, limit)) {
    std::fprintf(stderr,
                 "%s: within --timeout-s %g s matched %lld link_kpi writers and %lld "
                 "speed_command readers (need 1 each: the service's)\n",
                 name.c_str(), o.timeout_s, static_cast<long long>(kpi_listener.writers.count()),
                 static_cast<long long>(command_matches.readers.count()));
    return kExitCannotRun;
  }
  write_file_atomically(ready_path(o.run_dir, name), "matched\n");
  if (wait_signal({kStartSignal}, limit) == 0) {
    std::fprintf(stderr, "%s: no start signal within --timeout-s %g s\n", name.c_str(),
                 o.timeout_s);
    return kExitCannotRun;
  }

  const double cpu_start_s = process_cpu_s();
  const Clock::time_point first_command = Clock::now();
  fleet.start();
  const bool all_done = fleet.done.wait_at_least(span.size(), limit);
  const double cpu_end_s = process_cpu_s();
  // A KPI that arrived but was never taken (no on_data_available for it) is not lost on the
  // wire: said apart, since take_all relies on a late sample calling the listener again.
  const std::uint64_t untaken = all_done ? 0 : kpi_reader.get_unread_count();
  sender.stop();  // no write after this; then the entities, before what their listeners use
  participant.reset();

  const nlohmann::json problems = fleet.problems();
  nlohmann::json j;
  j["first_uav_id"] = span.first;
  j["last_uav_id"] = span.last;
  j["kpis"] = fleet.kpis.load();
  j["duplicates"] = fleet.duplicates.load();
  j["out_of_order"] = fleet.out_of_order.load();
  j["wrong_done"] = fleet.wrong_done.load();
  j["foreign"] = fleet.foreign.load();
  j["untaken"] = untaken;
  j["write_failures"] = write_failures.load();
  j["unfinished"] = problems["unfinished"];
  j["named"] = problems["named"];
  j["first_command_ns"] = steady_ns(first_command);
  j["last_kpi_ns"] = steady_ns(fleet.last_done());
  j["cpu_steady_s"] = cpu_end_s - cpu_start_s;
  j["cpu_process_s"] = cpu_end_s;  // the whole process, as skylink-stress counts its agents
  j["loops"] = fleet.loops.to_json();
  write_file_atomically(result_path(o.run_dir, name), j.dump() + "\n");
  const bool clean = all_done && fleet.duplicates == 0 && fleet.out_of_order == 0 &&
                     fleet.wrong_done == 0 && write_failures == 0;
  return clean ? kExitPass : kExitLost;
}

}  // namespace skylink::ceiling
