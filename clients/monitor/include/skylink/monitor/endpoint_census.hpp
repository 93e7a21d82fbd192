// Who takes part on the Skylink topics: the remote writers and readers that discovery
// reports, counted per topic (`skylink-monitor list`). Only endpoints in the monitor's own
// partition count, as only those would match it; the monitor's own endpoints do not.
#pragma once

#include <cstddef>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "skylink/dds/participant.hpp"

namespace skylink::monitor {

struct TopicCensus {
  std::string topic;
  std::string type;  // the type name the endpoints announce; "" when none is present
  std::size_t writers = 0;
  std::size_t readers = 0;
};

class EndpointCensus {
 public:
  // `partition` as in ParticipantConfig: "" = the default partition.
  explicit EndpointCensus(std::string partition);

  // From the discovery thread (ParticipantConfig::on_endpoint).
  void on_endpoint(const dds::EndpointEvent& event);
  // The monitor's own participant, whose endpoints are left out.
  void set_own_prefix(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix);

  // Every Skylink topic (in the order of dds::kAllTopics) and any other topic under the
  // skylink/ prefix that has endpoints, in name order after them.
  std::vector<TopicCensus> topics() const;

 private:
  struct Endpoint {
    std::string topic;
    std::string type;
    bool writer = true;
  };

  bool in_partition(const std::vector<std::string>& partitions) const;

  std::string partition_;
  mutable std::mutex mutex_;
  eprosima::fastrtps::rtps::GuidPrefix_t own_prefix_;
  std::map<eprosima::fastrtps::rtps::GUID_t, Endpoint> endpoints_;
};

}  // namespace skylink::monitor
