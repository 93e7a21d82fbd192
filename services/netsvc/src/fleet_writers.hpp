// The service's two DataWriters, registration_status and link_kpi, behind FleetPublisher: the
// fleet's events become samples here (dds::accepted_status / rejected_status, dds::to_dds_kpi).
// Disposal is unregister_instance with autodispose: the agents see the instance disposed, and
// the writer frees the instance once every reader has acknowledged it (Fast DDS keeps an
// instance that is only disposed).
#pragma once

#include <chrono>
#include <cstdint>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <functional>
#include <map>
#include <memory>
#include <mutex>

#include "fleet_publisher.hpp"
#include "skylink/dds/participant.hpp"

namespace skylink::netsvc {

class FleetWriters final : public FleetPublisher {
 public:
  // Throws std::runtime_error when a writer cannot be created.
  explicit FleetWriters(dds::Participant& participant);
  ~FleetWriters() override;
  FleetWriters(const FleetWriters&) = delete;
  FleetWriters& operator=(const FleetWriters&) = delete;

  // Called (on a DDS thread, no lock held) when the link_kpi writer matches a reader of a
  // participant it had no reader of. Set before readers can match.
  void on_new_kpi_participant(std::function<void(const dds::WriterGuid&)> callback);

  bool publish(const FleetEvent& event) override;
  bool kpi_reader_of(const dds::WriterGuid& participant) const override;

  // Waits, at most `timeout`, until every matched reader acknowledged everything written.
  void wait_acknowledged(std::chrono::milliseconds timeout);

 private:
  class KpiMatches;

  dds::Participant& participant_;
  std::unique_ptr<KpiMatches> kpi_matches_;               // the link_kpi writer's listener
  eprosima::fastdds::dds::DataWriter* status_ = nullptr;  // owned by participant_
  eprosima::fastdds::dds::DataWriter* kpi_ = nullptr;     // owned by participant_
};

}  // namespace skylink::netsvc
