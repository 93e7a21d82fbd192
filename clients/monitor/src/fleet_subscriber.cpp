#include "skylink/monitor/fleet_subscriber.hpp"

#include "skylink/batchPubSubTypes.h"
#include "skylink/commandPubSubTypes.h"
#include "skylink/dds/take_all.hpp"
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

FleetSubscriber::FleetSubscriber(dds::Participant& participant, FleetView& view)
    : participant_(participant), view_(view) {
  const std::pair<dds::TopicId, Listener::Take> readers[] = {
      {dds::TopicId::registration_status, &FleetSubscriber::take_statuses},
      {dds::TopicId::link_kpi, &FleetSubscriber::take_kpis},
      {dds::TopicId::speed_command, &FleetSubscriber::take_commands},
      {dds::TopicId::link_kpi_batch, &FleetSubscriber::take_kpi_batches},
      {dds::TopicId::speed_command_batch, &FleetSubscriber::take_command_batches},
  };
  try {
    for (const auto& [topic, take] : readers) {
      listeners_.push_back(std::make_unique<Listener>(*this, take));
      dds::ReaderOptions options;
      options.listener = listeners_.back().get();
      options.mask = fdds::StatusMask::data_available();
      options.profile_variant = kMonitorVariant;
      readers_.push_back(&participant_.create_reader(topic, options));
    }
  } catch (...) {
    for (fdds::DataReader* reader : readers_) participant_.delete_reader(*reader);
    throw;
  }
}

FleetSubscriber::~FleetSubscriber() {
  for (auto it = readers_.rbegin(); it != readers_.rend(); ++it) participant_.delete_reader(**it);
}

void FleetSubscriber::take_statuses(fdds::DataReader& reader) {
  dds::take_all<msg::RegistrationStatus>(
      reader, [&](const msg::RegistrationStatus& sample, const fdds::SampleInfo& info) {
        eprosima::fastrtps::rtps::GUID_t instance;
        eprosima::fastrtps::rtps::iHandle2GUID(instance, info.instance_handle);
        if (info.valid_data) {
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
    if (info.valid_data) view_.on_kpi(kpi, dds::writer_guid(info));
  });
}

void FleetSubscriber::take_kpi_batches(fdds::DataReader& reader) {
  dds::take_all<msg::LinkKpiBatch>(
      reader, [&](const msg::LinkKpiBatch& batch, const fdds::SampleInfo& info) {
        if (!info.valid_data) return;
        view_.on_kpi_batch();
        const dds::WriterGuid writer = dds::writer_guid(info);
        for (const msg::LinkKpi& kpi : batch.kpis()) view_.on_kpi(kpi, writer);
      });
}

void FleetSubscriber::take_commands(fdds::DataReader& reader) {
  dds::take_all<msg::SpeedCommand>(
      reader, [&](const msg::SpeedCommand& command, const fdds::SampleInfo& info) {
        if (info.valid_data) {
          view_.on_command(command.uav_id(), command.segment_index(), command.speed_mps());
        }
      });
}

void FleetSubscriber::take_command_batches(fdds::DataReader& reader) {
  dds::take_all<msg::SpeedCommandBatch>(
      reader, [&](const msg::SpeedCommandBatch& batch, const fdds::SampleInfo& info) {
        if (!info.valid_data) return;
        view_.on_command_batch();
        for (const msg::SpeedCommand& c : batch.commands()) {
          view_.on_command(c.uav_id(), c.segment_index(), c.speed_mps());
        }
      });
}

}  // namespace skylink::monitor
