// skylink-monitor echo --uav N: one UAV's KPI stream as it comes, YAML documents or NDJSON.
// link_kpi is read through a DDS-SQL content filter on the UAV (the service's writer filters,
// so the monitor receives this UAV's samples only) with the agents' reliable profile: a
// viewer of one UAV may ask the writer to resend, which its KEEP_LAST history bounds.
// Batched UAVs' KPIs come in link_kpi_batch samples, read best effort and picked here.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <deque>
#include <iostream>

#include "monitor_session.hpp"
#include "skylink/batchPubSubTypes.h"
#include "skylink/dds/take_all.hpp"
#include "skylink/monitor/commands.hpp"
#include "skylink/monitor/kpi_format.hpp"

namespace skylink::monitor {

namespace fdds = eprosima::fastdds::dds;

namespace {

// The KPIs the readers took, handed to the printing thread.
class KpiQueue {
 public:
  KpiQueue(std::uint32_t uav_id, StopFlag& stop) : uav_id_(uav_id), stop_(stop) {}

  void push(const msg::LinkKpi& kpi) {
    if (kpi.uav_id() != uav_id_) return;
    {
      const std::lock_guard lock(mutex_);
      // One reliable stream, one best-effort one: a segment is printed once, in order.
      if (last_ && kpi.segment_index() <= *last_ && kpi.segment_index() != 0) return;
      last_ = kpi.segment_index();
      queue_.push_back(kpi);
    }
    stop_.notify();
  }
  bool empty() const {
    const std::lock_guard lock(mutex_);
    return queue_.empty();
  }
  std::deque<msg::LinkKpi> take() {
    const std::lock_guard lock(mutex_);
    return std::exchange(queue_, {});
  }

 private:
  std::uint32_t uav_id_;
  StopFlag& stop_;
  mutable std::mutex mutex_;
  std::deque<msg::LinkKpi> queue_;
  std::optional<std::uint32_t> last_;
};

struct KpiListener final : fdds::DataReaderListener {
  KpiListener(KpiQueue& q, std::uint32_t id) : queue(q), uav_id(id) {}
  void on_subscription_matched(fdds::DataReader*,
                               const fdds::SubscriptionMatchedStatus& status) override {
    spdlog::info("uav={}: {} KPI writer(s) matched", uav_id, status.current_count);
  }
  void on_data_available(fdds::DataReader* reader) override {
    dds::take_all<msg::LinkKpi>(*reader, [&](const msg::LinkKpi& kpi, const fdds::SampleInfo& i) {
      if (i.valid_data) queue.push(kpi);
    });
  }
  KpiQueue& queue;
  std::uint32_t uav_id;
};

struct BatchListener final : fdds::DataReaderListener {
  explicit BatchListener(KpiQueue& q) : queue(q) {}
  void on_data_available(fdds::DataReader* reader) override {
    dds::take_all<msg::LinkKpiBatch>(
        *reader, [&](const msg::LinkKpiBatch& batch, const fdds::SampleInfo& i) {
          if (!i.valid_data) return;
          for (const msg::LinkKpi& kpi : batch.kpis()) queue.push(kpi);
        });
  }
  KpiQueue& queue;
};

FieldErrors check(const EchoArgs& args) {
  FieldErrors errors;
  if (!(std::isfinite(args.timeout_s) && args.timeout_s > 0.0)) {
    errors.push_back({"--timeout-s", fmt::format("{}", args.timeout_s), "> 0 s"});
  }
  if (args.count && *args.count == 0) errors.push_back({"--count", "0", ">= 1"});
  return errors;
}

}  // namespace

int run_echo(const MonitorArgs& common, const EchoArgs& args, StopFlag& stop) {
  return guarded([&] {
    MonitorSession session(common, check(args), FleetViewConfig{}, false);
    dds::Participant& participant = session.participant();
    KpiQueue queue(args.uav_id, stop);
    KpiListener kpi_listener(queue, args.uav_id);
    BatchListener batch_listener(queue);
    fdds::ContentFilteredTopic& filtered =
        participant.create_filtered_topic(dds::TopicId::link_kpi, "skylink_monitor_echo_kpi",
                                          "uav_id = %0", {std::to_string(args.uav_id)});
    dds::ReaderOptions kpi_options;
    kpi_options.listener = &kpi_listener;
    kpi_options.mask = fdds::StatusMask::data_available()
                       << fdds::StatusMask::subscription_matched();
    kpi_options.filtered_topic = &filtered;
    dds::ReaderOptions batch_options;
    batch_options.listener = &batch_listener;
    batch_options.mask = fdds::StatusMask::data_available();
    batch_options.profile_variant = kMonitorVariant;
    struct Readers {  // deleted before the listeners, on every way out
      dds::Participant& p;
      fdds::DataReader* kpi = nullptr;
      fdds::DataReader* batch = nullptr;
      ~Readers() {
        if (batch != nullptr) p.delete_reader(*batch);
        if (kpi != nullptr) p.delete_reader(*kpi);
      }
    } readers{participant};
    readers.kpi = &participant.create_reader(dds::TopicId::link_kpi, kpi_options);
    readers.batch = &participant.create_reader(dds::TopicId::link_kpi_batch, batch_options);
    spdlog::info("uav={}: listening on domain {} (up to {} s of silence)", args.uav_id,
                 common.domain, args.timeout_s);

    std::uint32_t printed = 0;
    const auto silence = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(args.timeout_s));
    for (;;) {
      if (stop.wait_for_or(silence, [&] { return !queue.empty(); })) {
        return kExitSignalBase + stop.signal();
      }
      std::deque<msg::LinkKpi> kpis = queue.take();
      if (kpis.empty()) {
        spdlog::error("uav={}: no KPI within {} s (is the UAV flying on domain {}?)", args.uav_id,
                      args.timeout_s, common.domain);
        return kExitTimedOut;
      }
      for (const msg::LinkKpi& kpi : kpis) {
        std::cout << (args.json ? kpi_to_json(kpi).dump() + "\n" : kpi_to_yaml(kpi));
        ++printed;
        if (kpi.done() || (args.count && printed >= *args.count)) {
          std::cout.flush();
          return kExitOk;
        }
      }
      std::cout.flush();
    }
  });
}

}  // namespace skylink::monitor
