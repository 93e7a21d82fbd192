#include "skylink/monitor/fleet_subscriber.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "skylink/batchPubSubTypes.h"
#include "skylink/commandPubSubTypes.h"
#include "skylink/dds/kpi_sample_filter.hpp"
#include "skylink/dds/status_translation.hpp"
#include "skylink/dds/take_all.hpp"
#include "skylink/dds/uav_id_filter.hpp"
#include "skylink/dds/writer_identity.hpp"

namespace skylink::monitor {

namespace fdds = eprosima::fastdds::dds;

struct FleetSubscriber::Listener final : fdds::DataReaderListener {
  using Take = void (FleetSubscriber::*)(fdds::DataReader&);
  Listener(FleetSubscriber& o, Take t) : owner(o), take(t) {}
  void on_data_available(fdds::DataReader* reader) override { (owner.*take)(*reader); }
  FleetSubscriber& owner;
  Take take;
};

namespace {

constexpr std::size_t kMaxFollowed = 16;
constexpr auto kFollowFor = std::chrono::seconds(60);
constexpr auto kLowFor = std::chrono::seconds(30);

}  // namespace

FleetSubscriber::FleetSubscriber(dds::Participant& participant, FleetView& view,
                                 const FleetSubscriberConfig& config)
    : participant_(participant), view_(view), config_(config) {
  std::vector<std::pair<dds::TopicId, Listener::Take>> readers = {
      {dds::TopicId::registration_status, &FleetSubscriber::take_statuses},
      {dds::TopicId::link_kpi, &FleetSubscriber::take_kpis},
      {dds::TopicId::link_kpi_batch, &FleetSubscriber::take_kpi_batches},
  };
  if (config_.commands) {
    readers.emplace_back(dds::TopicId::speed_command, &FleetSubscriber::take_commands);
    readers.emplace_back(dds::TopicId::speed_command_batch, &FleetSubscriber::take_command_batches);
  }
  try {
    if (config_.kpi_budget_per_s > 0.0) {
      sample_topic_ = &participant_.create_filtered_topic(
          dds::TopicId::link_kpi, "skylink_monitor_kpi_sample", dds::kKpiSampleFilterExpression,
          dds::kpi_sample_parameters({1, {}}), dds::kUavIdFilterClass);
    }
    for (const auto& [topic, take] : readers) {
      listeners_.push_back(std::make_unique<Listener>(*this, take));
      dds::ReaderOptions options;
      options.listener = listeners_.back().get();
      options.mask = fdds::StatusMask::data_available();
      options.profile_variant = kMonitorVariant;
      if (topic == dds::TopicId::link_kpi) options.filtered_topic = sample_topic_;
      readers_.push_back(&participant_.create_reader(topic, options));
    }
  } catch (...) {
    for (fdds::DataReader* reader : readers_) participant_.delete_reader(*reader);
    if (sample_topic_ != nullptr) participant_.delete_filtered_topic(*sample_topic_);
    throw;
  }
}

void FleetSubscriber::apply_sample() {
  if (sample_topic_ == nullptr) return;
  dds::KpiSample sample;
  sample.modulus = modulus_;
  for (const auto& [id, since] : followed_) sample.followed.push_back(id);
  const auto code = sample_topic_->set_expression_parameters(dds::kpi_sample_parameters(sample));
  if (code != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    spdlog::warn("kpi sample: Fast DDS refused the parameters (code {})", code());
  }
}

void FleetSubscriber::adapt_sample() {
  const auto now = std::chrono::steady_clock::now();
  const std::lock_guard lock(sample_mutex_);
  const double dt_s = std::chrono::duration<double>(now - adapted_at_).count();
  if (dt_s <= 0.0) return;
  const std::uint64_t segments = segments_advanced_.load(), batch = batch_kpis_.load();
  const double fleet_per_s = static_cast<double>(segments - adapted_segments_) / dt_s;
  estimated_kpis_per_s_ = fleet_per_s + static_cast<double>(batch - adapted_batch_kpis_) / dt_s;
  adapted_at_ = now;
  adapted_segments_ = segments;
  adapted_batch_kpis_ = batch;
  const std::size_t followed_before = followed_.size();
  followed_.erase(std::remove_if(followed_.begin(), followed_.end(),
                                 [now](const auto& f) { return now - f.second > kFollowFor; }),
                  followed_.end());
  if (sample_topic_ == nullptr) return;
  const double wanted = std::ceil(fleet_per_s / config_.kpi_budget_per_s);
  const auto n = static_cast<std::uint32_t>(
      std::clamp(wanted, 1.0, static_cast<double>(dds::kMaxKpiSampleModulus)));
  // Up at once. Down only when the sample would stay well within the budget at N / 2 for
  // kLowFor on end: right after N rose, the estimate is low until every UAV was sampled
  // again (N segments of each), and coming down on it made N swing between 3 and 40.
  if (n * 2 >= modulus_) low_since_.reset();
  if (n * 2 < modulus_ && !low_since_) low_since_ = now;
  const bool change = n > modulus_ || (low_since_ && now - *low_since_ >= kLowFor);
  if (change) low_since_.reset();
  if (change) {
    spdlog::info(
        "kpi sample: 1 in {} per UAV, plus the done ones (the fleet sends about {:.0f} "
        "KPIs/s; budget {:.0f}/s)",
        n, fleet_per_s, config_.kpi_budget_per_s);
    modulus_ = n;
  }
  if (change || followed_.size() != followed_before) apply_sample();
}

void FleetSubscriber::follow(std::uint32_t uav_id) {
  const auto now = std::chrono::steady_clock::now();
  const std::lock_guard lock(sample_mutex_);
  const auto it = std::find_if(followed_.begin(), followed_.end(),
                               [uav_id](const auto& f) { return f.first == uav_id; });
  if (it != followed_.end()) {
    it->second = now;
    return;
  }
  if (followed_.size() >= kMaxFollowed) {
    followed_.erase(
        std::min_element(followed_.begin(), followed_.end(),
                         [](const auto& a, const auto& b) { return a.second < b.second; }));
  }
  followed_.emplace_back(uav_id, now);
  apply_sample();
}

std::uint32_t FleetSubscriber::sample_modulus() const {
  const std::lock_guard lock(sample_mutex_);
  return modulus_;
}

double FleetSubscriber::estimated_kpis_per_s() const {
  const std::lock_guard lock(sample_mutex_);
  return estimated_kpis_per_s_;
}

FleetSubscriber::~FleetSubscriber() {
  for (auto it = readers_.rbegin(); it != readers_.rend(); ++it) participant_.delete_reader(**it);
  if (sample_topic_ != nullptr) participant_.delete_filtered_topic(*sample_topic_);
}

void FleetSubscriber::take_statuses(fdds::DataReader& reader) {
  dds::take_all<msg::RegistrationStatus>(
      reader, [&](const msg::RegistrationStatus& sample, const fdds::SampleInfo& info) {
        eprosima::fastrtps::rtps::GUID_t instance;
        eprosima::fastrtps::rtps::iHandle2GUID(instance, info.instance_handle);
        if (info.valid_data) {
          // A service's hello to a registration writer answers no UAV (status.idl); its
          // disposal finds no key below.
          if (dds::is_writer_heard(sample)) return;
          {
            const std::lock_guard lock(status_keys_mutex_);
            status_keys_[instance] = sample;
          }
          view_.on_status(sample, true, dds::writer_guid(info));
          return;
        }
        if (info.instance_state != fdds::NOT_ALIVE_DISPOSED_INSTANCE_STATE &&
            info.instance_state != fdds::NOT_ALIVE_NO_WRITERS_INSTANCE_STATE) {
          return;
        }
        msg::RegistrationStatus key;
        {
          const std::lock_guard lock(status_keys_mutex_);
          const auto it = status_keys_.find(instance);
          if (it == status_keys_.end()) return;  // never seen alive: nothing to withdraw
          key = it->second;
          status_keys_.erase(it);
        }
        view_.on_status(key, false, dds::writer_guid(info));
      });
}

void FleetSubscriber::take_kpis(fdds::DataReader& reader) {
  dds::take_all<msg::LinkKpi>(reader, [&](const msg::LinkKpi& kpi, const fdds::SampleInfo& info) {
    if (!info.valid_data) return;
    const auto [last, first_seen] = last_segment_.try_emplace(kpi.uav_id(), kpi.segment_index());
    // A UAV's first KPI in the sample counts as one; a later one as the segments in between
    // (a new mission, from segment 0 again, as its own index plus one).
    std::uint32_t advanced = 1;
    if (!first_seen) {
      advanced = kpi.segment_index() > last->second ? kpi.segment_index() - last->second
                                                    : kpi.segment_index() + 1;
      last->second = kpi.segment_index();
    }
    segments_advanced_.fetch_add(advanced, std::memory_order_relaxed);
    view_.on_kpi(kpi, dds::writer_guid(info));
  });
}

void FleetSubscriber::take_kpi_batches(fdds::DataReader& reader) {
  dds::take_all<msg::LinkKpiBatch>(
      reader, [&](const msg::LinkKpiBatch& batch, const fdds::SampleInfo& info) {
        if (!info.valid_data) return;
        view_.on_kpi_batch();
        batch_kpis_.fetch_add(batch.kpis().size(), std::memory_order_relaxed);
        const dds::WriterGuid writer = dds::writer_guid(info);
        for (const msg::LinkKpi& kpi : batch.kpis()) view_.on_kpi(kpi, writer);
      });
}

void FleetSubscriber::take_commands(fdds::DataReader& reader) {
  dds::take_all<msg::SpeedCommand>(
      reader, [&](const msg::SpeedCommand&, const fdds::SampleInfo& info) {
        if (info.valid_data) view_.count_commands(1);
      });
}

void FleetSubscriber::take_command_batches(fdds::DataReader& reader) {
  dds::take_all<msg::SpeedCommandBatch>(
      reader, [&](const msg::SpeedCommandBatch& batch, const fdds::SampleInfo& info) {
        if (!info.valid_data) return;
        view_.on_command_batch();
        view_.count_commands(batch.commands().size());
      });
}

}  // namespace skylink::monitor
