#include "skylink/monitor/endpoint_census.hpp"

#include <algorithm>
#include <string_view>

#include "skylink/dds/topics.hpp"

namespace skylink::monitor {

EndpointCensus::EndpointCensus(std::string partition) : partition_(std::move(partition)) {}

bool EndpointCensus::in_partition(const std::vector<std::string>& partitions) const {
  if (partition_.empty()) return partitions.empty();
  return std::find(partitions.begin(), partitions.end(), partition_) != partitions.end();
}

void EndpointCensus::on_endpoint(const dds::EndpointEvent& event) {
  if (std::string_view(event.topic_name).substr(0, dds::kTopicPrefix.size()) != dds::kTopicPrefix) {
    return;  // another application's topic on the same domain
  }
  const std::lock_guard lock(mutex_);
  if (!event.present || !in_partition(event.partitions)) {
    endpoints_.erase(event.guid);  // a QoS change can move an endpoint out of the partition
    return;
  }
  endpoints_[event.guid] = Endpoint{event.topic_name, event.type_name, event.writer};
}

void EndpointCensus::set_own_prefix(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) {
  const std::lock_guard lock(mutex_);
  own_prefix_ = prefix;
}

std::vector<TopicCensus> EndpointCensus::topics() const {
  std::vector<TopicCensus> out;
  for (const dds::TopicId id : dds::kAllTopics) out.push_back({dds::topic_name(id), "", 0, 0});
  const std::size_t known = out.size();
  const std::lock_guard lock(mutex_);
  for (const auto& [guid, endpoint] : endpoints_) {
    if (guid.guidPrefix == own_prefix_) continue;
    auto it = std::find_if(out.begin(), out.end(),
                           [&](const TopicCensus& t) { return t.topic == endpoint.topic; });
    if (it == out.end()) {
      out.push_back({endpoint.topic, "", 0, 0});
      it = out.end() - 1;
    }
    if (it->type.empty()) it->type = endpoint.type;
    ++(endpoint.writer ? it->writers : it->readers);
  }
  std::sort(out.begin() + static_cast<std::ptrdiff_t>(known), out.end(),
            [](const TopicCensus& a, const TopicCensus& b) { return a.topic < b.topic; });
  return out;
}

}  // namespace skylink::monitor
