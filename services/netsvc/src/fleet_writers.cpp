#include "fleet_writers.hpp"

#include <fastdds/rtps/common/InstanceHandle.h>

#include <fastdds/dds/common/InstanceHandle.hpp>
#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>

#include "skylink/dds/return_code.hpp"
#include "skylink/netsvc/loggers.hpp"

namespace skylink::netsvc {

namespace fdds = eprosima::fastdds::dds;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

namespace {

dds::WriterOptions writer_options() {
  dds::WriterOptions options;
  options.mask = fdds::StatusMask::none();
  options.edit_qos = [](fdds::DataWriterQos& qos) {
    // unregister_instance then also disposes: the agent sees NOT_ALIVE_DISPOSED.
    qos.writer_data_lifecycle().autodispose_unregistered_instances = true;
  };
  return options;
}

template <class T>
bool write(fdds::DataWriter& writer, const T& sample, const char* what) {
  T copy = sample;  // DataWriter::write takes a non-const pointer
  const ReturnCode code = writer.write(&copy, fdds::HANDLE_NIL);
  if (code == ReturnCode::RETCODE_OK) return true;
  logger(kDdsLog)->error("uav={}: write {} failed: {}", sample.uav_id(), what,
                         dds::return_code_name(code));
  return false;
}

template <class T>
void unregister(fdds::DataWriter& writer, std::uint32_t uav_id, const char* what) {
  T key;
  key.uav_id(uav_id);
  const ReturnCode code = writer.unregister_instance(&key, fdds::HANDLE_NIL);
  // PRECONDITION_NOT_MET: the writer holds no such instance (never written, or gone already).
  if (code != ReturnCode::RETCODE_OK && code != ReturnCode::RETCODE_PRECONDITION_NOT_MET) {
    logger(kDdsLog)->warn("uav={}: dispose {} failed: {}", uav_id, what,
                          dds::return_code_name(code));
  }
}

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

bool FleetWriters::publish_status(const msg::RegistrationStatus& status) {
  return write(*status_, status, "registration_status");
}

bool FleetWriters::publish_kpi(const msg::LinkKpi& kpi) {
  return write(*kpi_, kpi, "link_kpi");
}

void FleetWriters::dispose_status(std::uint32_t uav_id) {
  unregister<msg::RegistrationStatus>(*status_, uav_id, "registration_status");
}

void FleetWriters::dispose_kpi(std::uint32_t uav_id) {
  unregister<msg::LinkKpi>(*kpi_, uav_id, "link_kpi");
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
