// Which other services speak for this service's shard, as discovery shows them. A service
// that speaks (answers registrations, publishes KPIs) has a registration_status writer whose
// USER_DATA is its speaker tag: "skylink-netsvc partition=<p> shard=<shard_uav_ids>"
// (FleetWriters). A
// standby's writers are silent, tagged as a standby's, until it takes over, and it takes
// over when no other live speaker of its shard is left: a killed primary's writers go with its
// participant, at the end of its participant lease (docs/dds.md, "Hot standby").
#pragma once

#include <cstddef>
#include <mutex>
#include <set>
#include <string>

#include "skylink/dds/participant.hpp"

namespace skylink::netsvc {

// The USER_DATA of a speaking service's registration_status writer.
std::string speaker_tag(const std::string& partition, const std::string& shard_uav_ids);
// The USER_DATA of a standby's silent registration_status writer, before its takeover: not a
// speaker's, so no other standby counts it.
std::string standby_tag(const std::string& partition, const std::string& shard_uav_ids);

class ShardSpeakers {
 public:
  explicit ShardSpeakers(std::string tag) : tag_(std::move(tag)) {}

  // Every remote endpoint that appears or leaves (Participant's on_endpoint; any thread).
  void on_endpoint(const dds::EndpointEvent& event);
  // The live remote speakers of the shard now.
  std::size_t count() const;

 private:
  const std::string tag_;
  mutable std::mutex mutex_;
  std::set<eprosima::fastrtps::rtps::GUID_t> speakers_;
};

}  // namespace skylink::netsvc
