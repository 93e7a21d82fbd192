#include "shard_speakers.hpp"

#include "skylink/dds/topics.hpp"

namespace skylink::netsvc {

std::string speaker_tag(const std::string& partition, const std::string& shard_uav_ids) {
  return "skylink-netsvc partition=" + partition +
         " shard=" + (shard_uav_ids.empty() ? std::string("all") : shard_uav_ids);
}

std::string standby_tag(const std::string& partition, const std::string& shard_uav_ids) {
  return "skylink-netsvc-standby partition=" + partition +
         " shard=" + (shard_uav_ids.empty() ? std::string("all") : shard_uav_ids);
}

void ShardSpeakers::on_endpoint(const dds::EndpointEvent& event) {
  if (!event.writer || event.topic_name != dds::kRegistrationStatusTopic) return;
  const std::lock_guard lock(mutex_);
  if (!event.present) {
    speakers_.erase(event.guid);
  } else if (event.user_data == tag_) {
    speakers_.insert(event.guid);
  }
}

std::size_t ShardSpeakers::count() const {
  const std::lock_guard lock(mutex_);
  return speakers_.size();
}

}  // namespace skylink::netsvc
