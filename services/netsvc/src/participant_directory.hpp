// The names the remote participants announce, by GUID prefix, as discovery reports them
// (dds::ParticipantConfig::on_participant): the identity of a registering participant for
// the uav_id allocation (uav_id_owners.hpp). Any thread.
#pragma once

#include <map>
#include <mutex>
#include <optional>
#include <string>

#include "skylink/dds/participant.hpp"

namespace skylink::netsvc {

class ParticipantDirectory {
 public:
  void update(const dds::ParticipantEvent& event) {
    const std::lock_guard lock(mutex_);
    if (event.present) {
      names_[event.prefix] = event.name;
    } else {
      names_.erase(event.prefix);
    }
  }

  // nullopt: not (or no longer) discovered.
  std::optional<std::string> name_of(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) const {
    const std::lock_guard lock(mutex_);
    const auto it = names_.find(prefix);
    if (it == names_.end()) return std::nullopt;
    return it->second;
  }

 private:
  mutable std::mutex mutex_;
  std::map<eprosima::fastrtps::rtps::GuidPrefix_t, std::string> names_;
};

}  // namespace skylink::netsvc
