#include "fleet_writers.hpp"

#include <fastdds/rtps/common/InstanceHandle.h>

#include <algorithm>
#include <fastdds/dds/common/InstanceHandle.hpp>
#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>

#include "skylink/batch.h"
#include "skylink/dds/kpi_translation.hpp"
#include "skylink/dds/return_code.hpp"
#include "skylink/dds/status_translation.hpp"
#include "skylink/netsvc/loggers.hpp"

namespace skylink::netsvc {

namespace fdds = eprosima::fastdds::dds;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

namespace {

dds::WriterOptions writer_options() {
  dds::WriterOptions options;
  options.mask = fdds::StatusMask::none();
  // The profiles' QoS as they are. unregister_instance also disposes (DDS's default
  // autodispose_unregistered_instances = true, which no profile changes; dds_qos_test checks
  // it): the agent sees NOT_ALIVE_DISPOSED.
  return options;
}

template <class T>
bool write(fdds::DataWriter& writer, T sample, const char* what) {
  const ReturnCode code = writer.write(&sample, fdds::HANDLE_NIL);
  if (code == ReturnCode::RETCODE_OK) return true;
  logger(kDdsLog)->error("uav={}: write {} failed: {}", sample.uav_id(), what,
                         dds::return_code_name(code));
  return false;
}

template <class T>
bool unregister(fdds::DataWriter& writer, T key, const char* what) {
  const std::uint32_t uav_id = key.uav_id();
  const ReturnCode code = writer.unregister_instance(&key, fdds::HANDLE_NIL);
  // PRECONDITION_NOT_MET: the writer holds no such instance (never written, or gone already).
  if (code != ReturnCode::RETCODE_OK && code != ReturnCode::RETCODE_PRECONDITION_NOT_MET) {
    logger(kDdsLog)->warn("uav={}: dispose {} failed: {}", uav_id, what,
                          dds::return_code_name(code));
    return false;
  }
  return true;
}

// The key members of a batch's instance (batch.idl).
msg::LinkKpiBatch batch_key_sample(const BatchKey& batch) {
  msg::LinkKpiBatch sample;
  sample.batch_id(batch.batch_id);
  std::copy(std::begin(batch.owner.value), std::end(batch.owner.value),
            sample.owner_prefix().begin());
  return sample;
}

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

}  // namespace

// Matched link_kpi (or link_kpi_batch) readers, counted per participant (GUID prefix).
class FleetWriters::KpiMatches final : public fdds::DataWriterListener {
 public:
  KpiMatches(const char* topic, bool batched) : topic_(topic), batched_(batched) {}

  void on_publication_matched(fdds::DataWriter*,
                              const fdds::PublicationMatchedStatus& status) override {
    const dds::WriterGuid reader =
        eprosima::fastrtps::rtps::iHandle2GUID(status.last_subscription_handle);
    bool first = false;
    std::function<void(const dds::WriterGuid&, bool)> callback;
    {
      const std::lock_guard lock(mutex_);
      int& count = readers_[reader.guidPrefix];
      if (status.current_count_change > 0) {
        first = count == 0;
        ++count;
      } else if (--count <= 0) {
        readers_.erase(reader.guidPrefix);
      }
      callback = callback_;
    }
    logger(kDdsLog)->debug("topic={}: reader {} {}", topic_, dds::to_string(reader),
                           status.current_count_change > 0 ? "matched" : "unmatched");
    if (first && callback) callback(reader, batched_);
  }

  bool has(const dds::WriterGuid& participant) const {
    const std::lock_guard lock(mutex_);
    return readers_.count(participant.guidPrefix) != 0;
  }

  void set_callback(std::function<void(const dds::WriterGuid&, bool)> callback) {
    const std::lock_guard lock(mutex_);
    callback_ = std::move(callback);
  }

 private:
  const char* topic_;
  bool batched_;
  mutable std::mutex mutex_;
  std::map<eprosima::fastrtps::rtps::GuidPrefix_t, int> readers_;
  std::function<void(const dds::WriterGuid&, bool)> callback_;
};

FleetWriters::FleetWriters(dds::Participant& participant, Counters& counters,
                           const std::string& tag)
    : participant_(participant),
      counters_(counters),
      kpi_matches_(std::make_unique<KpiMatches>(dds::kLinkKpiTopic, false)),
      batch_matches_(std::make_unique<KpiMatches>(dds::kLinkKpiBatchTopic, true)),
      batcher_(
          [this](const BatchKey& b, std::uint32_t round, std::vector<msg::LinkKpi> kpis) {
            return write_batch(b, round, std::move(kpis));
          },
          [this](const BatchKey& b) { dispose_batch(b); }, msg::MAX_BATCH_UAVS) {
  dds::WriterOptions status_options = writer_options();
  status_options.edit_qos = [&tag](fdds::DataWriterQos& qos) {
    qos.user_data().data_vec(std::vector<eprosima::fastrtps::rtps::octet>(tag.begin(), tag.end()));
  };
  status_ = &participant_.create_writer(dds::TopicId::registration_status, status_options);
  try {
    dds::WriterOptions kpi_options = writer_options();
    kpi_options.listener = kpi_matches_.get();
    kpi_options.mask = fdds::StatusMask::publication_matched();
    kpi_ = &participant_.create_writer(dds::TopicId::link_kpi, kpi_options);
    dds::WriterOptions batch_options = kpi_options;
    batch_options.listener = batch_matches_.get();
    kpi_batch_ = &participant_.create_writer(dds::TopicId::link_kpi_batch, batch_options);
  } catch (...) {
    if (kpi_ != nullptr) participant_.delete_writer(*kpi_);
    participant_.delete_writer(*status_);
    throw;
  }
}

// Reverse order of creation.
FleetWriters::~FleetWriters() {
  try {
    participant_.delete_writer(*kpi_batch_);
    participant_.delete_writer(*kpi_);
    participant_.delete_writer(*status_);
  } catch (const std::exception& e) {  // the participant deletes what is left
    logger(kDdsLog)->error("deleting the service writers: {}", e.what());
  }
}

bool FleetWriters::retag(const std::string& tag) {
  fdds::DataWriterQos qos = status_->get_qos();
  qos.user_data().data_vec(std::vector<eprosima::fastrtps::rtps::octet>(tag.begin(), tag.end()));
  return status_->set_qos(qos) == ReturnCode::RETCODE_OK;
}

void FleetWriters::on_new_kpi_participant(
    std::function<void(const dds::WriterGuid&, bool batched)> callback) {
  kpi_matches_->set_callback(callback);
  batch_matches_->set_callback(std::move(callback));
}

void FleetWriters::set_batch_schedule(KpiBatcher::Schedule schedule) {
  batcher_.set_schedule(std::move(schedule));
}

bool FleetWriters::kpi_reader_of(const dds::WriterGuid& participant, bool batched) const {
  return (batched ? batch_matches_ : kpi_matches_)->has(participant);
}

void FleetWriters::expect_batch_kpis(const BatchKey& batch, std::size_t commands) {
  batcher_.expect(batch, commands);
}

void FleetWriters::flush_batches() {
  batcher_.flush_all();
}

bool FleetWriters::write_batch(const BatchKey& batch, std::uint32_t round,
                               std::vector<msg::LinkKpi> kpis) {
  msg::LinkKpiBatch sample = batch_key_sample(batch);
  sample.round(round);
  const std::size_t entries = kpis.size();
  sample.kpis(std::move(kpis));
  const ReturnCode code = kpi_batch_->write(&sample, fdds::HANDLE_NIL);
  if (code != ReturnCode::RETCODE_OK) {
    logger(kDdsLog)->error("batch={} owner={}: write link_kpi_batch of {} KPIs failed: {}",
                           batch.batch_id, dds::to_string(batch.owner), entries,
                           dds::return_code_name(code));
    return false;
  }
  Counters::bump(counters_.kpi_batches_published);
  return true;
}

void FleetWriters::dispose_batch(const BatchKey& batch) {
  msg::LinkKpiBatch key = batch_key_sample(batch);
  const ReturnCode code = kpi_batch_->unregister_instance(&key, fdds::HANDLE_NIL);
  if (code != ReturnCode::RETCODE_OK && code != ReturnCode::RETCODE_PRECONDITION_NOT_MET) {
    logger(kDdsLog)->warn("batch={}: dispose link_kpi_batch failed: {}", batch.batch_id,
                          dds::return_code_name(code));
  }
}

bool FleetWriters::publish(const FleetEvent& event) {
  return std::visit(
      Overloaded{
          [this](const StatusAccepted& e) {
            const dds::MissionEcho echo{e.segments, e.v_min_mps, e.v_max_mps, e.v_step_mps};
            return write(*status_, dds::accepted_status({e.uav_id, e.registration_writer}, echo),
                         "registration_status");
          },
          [this](const StatusRejected& e) {
            return write(
                *status_,
                dds::rejected_status({e.uav_id, e.registration_writer}, e.reason_code, e.reason),
                "registration_status");
          },
          [this](const SegmentKpi& e) {
            const dds::NextSpeedRange next{e.next_v_lo_mps, e.next_v_hi_mps};
            msg::LinkKpi kpi = dds::to_dds_kpi(e.uav_id, e.segment, e.altitude_m, next);
            if (e.batch.batched()) {
              batcher_.add(e.batch, std::move(kpi), e.joins_batch);
              return true;
            }
            return write(*kpi_, std::move(kpi), "link_kpi");
          },
          [this](const BatchKpiSkipped& e) {
            batcher_.skip(e.batch);
            return true;
          },
          [this](const StatusDisposed& e) {
            return unregister(*status_, dds::status_key_sample({e.uav_id, e.registration_writer}),
                              "registration_status");
          },
          [this](const KpiDisposed& e) {
            if (e.batch.batched()) {
              batcher_.leave(e.batch);
              return true;
            }
            msg::LinkKpi key;
            key.uav_id(e.uav_id);
            return unregister(*kpi_, std::move(key), "link_kpi");
          }},
      event);
}

void FleetWriters::hello(const dds::WriterGuid& registration_writer) {
  if (!greeted_.insert(registration_writer).second) return;
  if (write(*status_, dds::writer_heard_status(registration_writer), "registration_status hello")) {
    logger(kDdsLog)->debug("registration writer {} matched: hello written",
                           dds::to_string(registration_writer));
  }
}

void FleetWriters::end_hello(const dds::WriterGuid& registration_writer) {
  if (greeted_.erase(registration_writer) == 0) return;
  unregister(*status_, dds::status_key_sample({msg::WRITER_HEARD_UAV_ID, registration_writer}),
             "registration_status hello");
}

void FleetWriters::wait_acknowledged(std::chrono::milliseconds timeout) {
  const auto seconds = std::chrono::duration<double>(timeout).count();
  const eprosima::fastrtps::Duration_t max_wait(seconds);
  for (fdds::DataWriter* writer : {status_, kpi_, kpi_batch_}) {
    const ReturnCode code = writer->wait_for_acknowledgments(max_wait);
    if (code != ReturnCode::RETCODE_OK) {
      logger(kDdsLog)->warn("{}: not every reader acknowledged within {} s ({})",
                            writer->get_topic()->get_name(), seconds, dds::return_code_name(code));
    }
  }
}

}  // namespace skylink::netsvc
