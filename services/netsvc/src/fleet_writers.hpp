// The service's DataWriters, registration_status, link_kpi and link_kpi_batch, behind
// FleetPublisher: the fleet's events become samples here (dds::accepted_status /
// rejected_status, dds::to_dds_kpi; batched UAVs' KPIs through the KpiBatcher).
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
#include <set>

#include "counters.hpp"
#include "fleet_publisher.hpp"
#include "kpi_batcher.hpp"
#include "skylink/dds/participant.hpp"

namespace skylink::netsvc {

class FleetWriters final : public FleetPublisher {
 public:
  // Throws std::runtime_error when a writer cannot be created. `tag` goes into the
  // registration_status writer's USER_DATA: a speaker's tag, by which the services of one
  // shard find the one that speaks for it, or a silent standby's (shard_speakers.hpp).
  FleetWriters(dds::Participant& participant, Counters& counters, const std::string& tag);
  // Sets the registration_status writer's USER_DATA to `tag` (a standby that takes over
  // becomes a speaker); discovery announces the change. False if Fast DDS refused it.
  bool retag(const std::string& tag);
  ~FleetWriters() override;
  FleetWriters(const FleetWriters&) = delete;
  FleetWriters& operator=(const FleetWriters&) = delete;

  // Called (on a DDS thread, no lock held) when the link_kpi writer (batched: the
  // link_kpi_batch writer) matches a reader of a participant it had no reader of. Set before
  // readers can match.
  void on_new_kpi_participant(std::function<void(const dds::WriterGuid&, bool batched)> callback);
  // Where the batcher arms its flush bound (the service's timer). Set before any KPI.
  void set_batch_schedule(KpiBatcher::Schedule schedule);

  bool publish(const FleetEvent& event) override;
  bool kpi_reader_of(const dds::WriterGuid& participant, bool batched) const override;
  void expect_batch_kpis(const BatchKey& batch, std::size_t commands) override;
  // Writes every gathered batch KPI now (deactivate).
  void flush_batches();

  // The hello to a registration writer (status.idl): written when the service's registration
  // reader matched it, unregistered by end_hello when its first Registration arrived or it
  // went away (so a writer is greeted once per match and no hello outlives the need). On the
  // registration thread only.
  void hello(const dds::WriterGuid& registration_writer);
  void end_hello(const dds::WriterGuid& registration_writer);

  // Waits, at most `timeout`, until every matched reader acknowledged everything written.
  void wait_acknowledged(std::chrono::milliseconds timeout);

 private:
  class KpiMatches;

  bool write_batch(const BatchKey& batch, std::uint32_t round, std::vector<msg::LinkKpi> kpis);
  void dispose_batch(const BatchKey& batch);

  dds::Participant& participant_;
  Counters& counters_;
  std::unique_ptr<KpiMatches> kpi_matches_;    // the link_kpi writer's listener
  std::unique_ptr<KpiMatches> batch_matches_;  // the link_kpi_batch writer's listener
  KpiBatcher batcher_;
  std::set<dds::WriterGuid> greeted_;                     // registration writers with a live hello
  eprosima::fastdds::dds::DataWriter* status_ = nullptr;  // owned by participant_
  eprosima::fastdds::dds::DataWriter* kpi_ = nullptr;     // owned by participant_
  eprosima::fastdds::dds::DataWriter* kpi_batch_ = nullptr;  // owned by participant_
};

}  // namespace skylink::netsvc
