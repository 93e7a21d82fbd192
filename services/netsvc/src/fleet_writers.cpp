#include "fleet_writers.hpp"

#include <fastdds/rtps/common/InstanceHandle.h>

#include <fastdds/dds/common/InstanceHandle.hpp>
#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>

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

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

}  // namespace

// Matched link_kpi readers, counted per participant (GUID prefix).
class FleetWriters::KpiMatches final : public fdds::DataWriterListener {
 public:
  void on_publication_matched(fdds::DataWriter*,
                              const fdds::PublicationMatchedStatus& status) override {
    const dds::WriterGuid reader =
        eprosima::fastrtps::rtps::iHandle2GUID(status.last_subscription_handle);
    bool first = false;
    std::function<void(const dds::WriterGuid&)> callback;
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
    logger(kDdsLog)->debug("topic=skylink/link_kpi: reader {} {}", dds::to_string(reader),
                           status.current_count_change > 0 ? "matched" : "unmatched");
    if (first && callback) callback(reader);
  }

  bool has(const dds::WriterGuid& participant) const {
    const std::lock_guard lock(mutex_);
    return readers_.count(participant.guidPrefix) != 0;
  }

  void set_callback(std::function<void(const dds::WriterGuid&)> callback) {
    const std::lock_guard lock(mutex_);
    callback_ = std::move(callback);
  }

 private:
  mutable std::mutex mutex_;
  std::map<eprosima::fastrtps::rtps::GuidPrefix_t, int> readers_;
  std::function<void(const dds::WriterGuid&)> callback_;
};

FleetWriters::FleetWriters(dds::Participant& participant)
    : participant_(participant), kpi_matches_(std::make_unique<KpiMatches>()) {
  status_ = &participant_.create_writer(dds::TopicId::registration_status, writer_options());
  try {
    dds::WriterOptions kpi_options = writer_options();
    kpi_options.listener = kpi_matches_.get();
    kpi_options.mask = fdds::StatusMask::publication_matched();
    kpi_ = &participant_.create_writer(dds::TopicId::link_kpi, kpi_options);
  } catch (...) {
    participant_.delete_writer(*status_);
    throw;
  }
}

// Reverse order of creation.
FleetWriters::~FleetWriters() {
  try {
    participant_.delete_writer(*kpi_);
    participant_.delete_writer(*status_);
  } catch (const std::exception& e) {  // the participant deletes what is left
    logger(kDdsLog)->error("deleting the service writers: {}", e.what());
  }
}

void FleetWriters::on_new_kpi_participant(std::function<void(const dds::WriterGuid&)> callback) {
  kpi_matches_->set_callback(std::move(callback));
}

bool FleetWriters::kpi_reader_of(const dds::WriterGuid& participant) const {
  return kpi_matches_->has(participant);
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
            return write(*kpi_, dds::to_dds_kpi(e.uav_id, e.segment, e.altitude_m, next),
                         "link_kpi");
          },
          [this](const StatusDisposed& e) {
            return unregister(*status_, dds::status_key_sample({e.uav_id, e.registration_writer}),
                              "registration_status");
          },
          [this](const KpiDisposed& e) {
            msg::LinkKpi key;
            key.uav_id(e.uav_id);
            return unregister(*kpi_, std::move(key), "link_kpi");
          }},
      event);
}

void FleetWriters::wait_acknowledged(std::chrono::milliseconds timeout) {
  const auto seconds = std::chrono::duration<double>(timeout).count();
  const eprosima::fastrtps::Duration_t max_wait(seconds);
  for (fdds::DataWriter* writer : {status_, kpi_}) {
    const ReturnCode code = writer->wait_for_acknowledgments(max_wait);
    if (code != ReturnCode::RETCODE_OK) {
      logger(kDdsLog)->warn("{}: not every reader acknowledged within {} s ({})",
                            writer->get_topic()->get_name(), seconds, dds::return_code_name(code));
    }
  }
}

}  // namespace skylink::netsvc
