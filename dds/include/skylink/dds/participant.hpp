// One DDS participant per process, with the six Skylink topics. RAII: the constructor loads
// the QoS profiles, creates the DomainParticipant, registers the six types, creates the
// topics, one Publisher and one Subscriber; the destructor deletes everything it created in
// reverse order of creation, dependents first (readers, writers, filtered topics, subscriber,
// publisher, topics, participant). Every Fast DDS failure throws std::runtime_error with a message.
// create_* and delete_* may be called from several threads.
//
// Listeners passed to create_writer / create_reader must outlive the entity: delete the
// entity first (delete_writer / delete_reader) or keep the listener alive longer than this.
#pragma once

#include <fastdds/rtps/common/Guid.h>

#include <array>
#include <cstdint>
#include <fastdds/dds/core/status/StatusMask.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/ContentFilteredTopic.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/rtps/common/GuidPrefix_t.hpp>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "skylink/dds/qos_profiles.hpp"
#include "skylink/dds/security.hpp"
#include "skylink/dds/topics.hpp"

namespace skylink::dds {

// A remote participant appeared (present) or left (lease expired, or it was deleted), with the
// name it announces (DomainParticipantQos::name).
struct ParticipantEvent {
  eprosima::fastrtps::rtps::GuidPrefix_t prefix;
  std::string name;
  bool present = true;
};

// A remote writer or reader appeared (present) or went away, on any topic of the domain.
struct EndpointEvent {
  eprosima::fastrtps::rtps::GUID_t guid;
  std::string topic_name;
  std::string type_name;
  std::vector<std::string> partitions;  // empty: the default partition
  bool writer = true;                   // false: a reader
  bool present = true;
  std::string user_data;  // the endpoint's USER_DATA QoS, as text ("" if none)
};

struct ParticipantConfig {
  std::uint32_t domain_id = 0;   // DDS domain; 0..232 with the default port mapping
  std::string qos_file;          // Fast DDS profiles XML; "" = the embedded skylink_qos.xml
  std::string name = "skylink";  // participant name seen in discovery
  // DDS partition of the Publisher and Subscriber; "" = the default partition. Endpoints in
  // different partitions never match, so two fleets (or two tests) can share a domain.
  std::string partition;
  QosOverrides overrides;
  // Called from a Fast DDS discovery thread for every remote participant that appears or
  // leaves; must be quick and not call back into this Participant. Empty = not asked.
  std::function<void(const ParticipantEvent&)> on_participant;
  // The same, from the same threads and with the same rules, for every remote writer and
  // reader that appears or leaves. Empty = not asked.
  std::function<void(const EndpointEvent&)> on_endpoint;
  // DDS Security (security.hpp). Enabled: the files are checked before the participant is
  // created (SecurityError names every bad file) and the builtin plugins are configured;
  // every remote participant that fails authentication is logged ("dds" logger, warn).
  SecurityConfig security;
};

using WriterQosEdit = std::function<void(eprosima::fastdds::dds::DataWriterQos&)>;
using ReaderQosEdit = std::function<void(eprosima::fastdds::dds::DataReaderQos&)>;

struct WriterOptions {
  eprosima::fastdds::dds::DataWriterListener* listener = nullptr;  // not owned
  eprosima::fastdds::dds::StatusMask mask = eprosima::fastdds::dds::StatusMask::all();
  WriterQosEdit edit_qos;  // runs last, on the profile QoS with the overrides applied
};

struct ReaderOptions {
  eprosima::fastdds::dds::DataReaderListener* listener = nullptr;  // not owned
  eprosima::fastdds::dds::StatusMask mask = eprosima::fastdds::dds::StatusMask::all();
  ReaderQosEdit edit_qos;  // runs last, on the profile QoS with the overrides applied
  // Read through this filtered topic (from create_filtered_topic) instead of the plain topic.
  eprosima::fastdds::dds::ContentFilteredTopic* filtered_topic = nullptr;
  // A variant of the topic's reader profile, e.g. kShardVariant; "" = the topic's own.
  std::string profile_variant;
};

class Participant {
 public:
  explicit Participant(const ParticipantConfig& config);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;
  Participant(Participant&&) = delete;
  Participant& operator=(Participant&&) = delete;

  eprosima::fastdds::dds::DomainParticipant& domain_participant() { return *participant_; }
  eprosima::fastdds::dds::Publisher& publisher() { return *publisher_; }
  eprosima::fastdds::dds::Subscriber& subscriber() { return *subscriber_; }
  eprosima::fastdds::dds::Topic& topic(TopicId id);
  const ParticipantConfig& config() const { return config_; }
  // With security enabled: this participant's certificate subject and validity; else empty.
  const SecurityIdentity& security_identity() const { return security_identity_; }

  // A writer / reader on the topic with the topic's profile, the overrides and the edit.
  eprosima::fastdds::dds::DataWriter& create_writer(TopicId id, const WriterOptions& options = {});
  eprosima::fastdds::dds::DataReader& create_reader(TopicId id, const ReaderOptions& options = {});

  // A ContentFilteredTopic over the topic. With no filter class it is the DDS-SQL filter, e.g.
  // expression "uav_id = %0" and parameters {"17"}; with kUavIdFilterClass (uav_id_filter.hpp,
  // registered on every Participant) expression "uav_id" and parameters {"1-50", "60"}.
  // The name must be unique in the participant.
  eprosima::fastdds::dds::ContentFilteredTopic& create_filtered_topic(
      TopicId id, const std::string& name, const std::string& expression,
      const std::vector<std::string>& parameters, const std::string& filter_class = {});

  // Deletes an entity created by this participant before the destructor would.
  void delete_writer(eprosima::fastdds::dds::DataWriter& writer);
  void delete_reader(eprosima::fastdds::dds::DataReader& reader);
  void delete_filtered_topic(eprosima::fastdds::dds::ContentFilteredTopic& filtered_topic);

 private:
  void delete_all() noexcept;

  class DiscoveryListener;

  ParticipantConfig config_;
  SecurityIdentity security_identity_;
  std::unique_ptr<DiscoveryListener> discovery_listener_;             // outlives participant_
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;  // owned by the factory
  std::array<eprosima::fastdds::dds::Topic*, kAllTopics.size()> topics_{};
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::mutex entities_mutex_;  // guards the three lists below
  std::vector<eprosima::fastdds::dds::ContentFilteredTopic*> filtered_topics_;
  std::vector<eprosima::fastdds::dds::DataWriter*> writers_;
  std::vector<eprosima::fastdds::dds::DataReader*> readers_;
};

}  // namespace skylink::dds
