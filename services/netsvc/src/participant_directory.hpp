// The identity of a registering participant for the uav_id allocation (uav_id_owners.hpp), by
// GUID prefix. Without DDS Security: the name it announces, as discovery reports it
// (dds::ParticipantConfig::on_participant), which anyone can choose. With it: the certificate
// subject it was authenticated with, read from the prefix itself (dds::prefix_from_subject),
// which nobody can choose. Any thread.
#pragma once

#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "skylink/dds/participant.hpp"
#include "skylink/dds/security.hpp"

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

  // From now on, identities are these certificate subjects (the uav_id_owners identities).
  void identify_by_certificate(std::vector<std::pair<std::string, dds::SubjectGuidBits>> subjects) {
    const std::lock_guard lock(mutex_);
    by_certificate_ = true;
    subjects_ = std::move(subjects);
  }

  // The announced name (nullopt: not, or no longer, discovered), or with certificates the
  // subject among those given whose bits the prefix carries (nullopt: none of them).
  std::optional<std::string> identity_of(
      const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) const {
    const std::lock_guard lock(mutex_);
    if (by_certificate_) {
      for (const auto& [subject, bits] : subjects_) {
        if (dds::prefix_from_subject(prefix, bits)) return subject;
      }
      return std::nullopt;
    }
    const auto it = names_.find(prefix);
    if (it == names_.end()) return std::nullopt;
    return it->second;
  }

 private:
  mutable std::mutex mutex_;
  std::map<eprosima::fastrtps::rtps::GuidPrefix_t, std::string> names_;
  bool by_certificate_ = false;
  std::vector<std::pair<std::string, dds::SubjectGuidBits>> subjects_;
};

}  // namespace skylink::netsvc
