#include "skylink/dds/participant.hpp"

#include <fastdds/rtps/builtin/data/ReaderProxyData.h>
#include <fastdds/rtps/builtin/data/WriterProxyData.h>

#include <algorithm>
#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/dds/topic/qos/TopicQos.hpp>
#include <mutex>
#include <set>
#include <stdexcept>

#include "skylink/batchTypeObject.h"
#include "skylink/commandTypeObject.h"
#include "skylink/dds/dds_logger.hpp"
#include "skylink/dds/return_code.hpp"
#include "skylink/dds/topic_traits.hpp"
#include "skylink/dds/uav_id_filter.hpp"
#include "skylink/dds/writer_identity.hpp"
#include "skylink/kpiTypeObject.h"
#include "skylink/registrationTypeObject.h"
#include "skylink/statusTypeObject.h"

namespace skylink::dds {

namespace fdds = eprosima::fastdds::dds;

namespace {

constexpr std::uint32_t kRegistrationSizeSlack = 2;

std::size_t index_of(TopicId id) {
  return static_cast<std::size_t>(id);
}

// The DDS-SQL filter of a ContentFilteredTopic needs each type's TypeObject. fastddsgen 2.3
// registers it from the *data type's* default constructor, not the PubSubType's, so a filter
// created before the first sample is constructed fails with "No TypeObject found": register
// them explicitly, once per process.
void register_type_objects() {
  static std::once_flag once;
  std::call_once(once, [] {
    registerregistrationTypes();
    registerstatusTypes();
    registerkpiTypes();
    registercommandTypes();
    registerbatchTypes();
  });
}

// No TypeObject or TypeInformation in the discovery data: a peer that lacks our types (the
// Fast DDS 2.9 Discovery Server, any generic tool) builds them from those and crashes on
// Registration's sequence of structs (eProsima/Fast-DDS #3296). Matching is by type name;
// the local TypeObjects (register_type_objects) still serve the DDS-SQL filter.
void no_type_object_on_the_wire(eprosima::fastdds::dds::TopicDataType& type) {
  type.auto_fill_type_object(false);
  type.auto_fill_type_information(false);
}

template <class T>
fdds::TypeSupport make_type_support() {
  auto* type = new typename TopicTraits<T>::PubSubType();
  no_type_object_on_the_wire(*type);
  return fdds::TypeSupport(type);  // takes ownership (Fast DDS API)
}

fdds::TypeSupport type_support(TopicId id) {
  switch (id) {
    case TopicId::registration: {
      // The registration reader preallocates payloads of the type's bound (1024 waypoints,
      // about 16.5 KiB) and Fast DDS drops a larger sample before the service sees it. The
      // generated serializer does not enforce the bound, and a registration with too many
      // waypoints must reach the service to be rejected with a reason: so the type admits
      // twice the bound on the wire.
      auto* type = new TopicTraits<msg::Registration>::PubSubType();
      no_type_object_on_the_wire(*type);
      type->m_typeSize *= kRegistrationSizeSlack;
      return fdds::TypeSupport(type);  // takes ownership
    }
    case TopicId::registration_status:
      return make_type_support<msg::RegistrationStatus>();
    case TopicId::link_kpi:
      return make_type_support<msg::LinkKpi>();
    case TopicId::speed_command:
      return make_type_support<msg::SpeedCommand>();
    case TopicId::link_kpi_batch:
      return make_type_support<msg::LinkKpiBatch>();
    case TopicId::speed_command_batch:
      return make_type_support<msg::SpeedCommandBatch>();
  }
  throw std::logic_error("unknown TopicId");
}

// Removes `entity` from `list`; false if this participant did not create it.
template <class T>
bool forget(std::vector<T*>& list, const T* entity) {
  const auto it = std::find(list.begin(), list.end(), entity);
  if (it == list.end()) {
    return false;
  }
  list.erase(it);
  return true;
}

}  // namespace

// Reports remote participants to ParticipantConfig::on_participant, and logs the ones that
// fail authentication. Discovery callbacks are not statuses: they come with
// StatusMask::none(), which keeps every entity's statuses away from this listener.
class Participant::DiscoveryListener final : public fdds::DomainParticipantListener {
 public:
  DiscoveryListener(std::function<void(const ParticipantEvent&)> on_participant,
                    std::function<void(const EndpointEvent&)> on_endpoint)
      : callback_(std::move(on_participant)), on_endpoint_(std::move(on_endpoint)) {}

  void onParticipantAuthentication(
      fdds::DomainParticipant*,
      eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override {
    using Status = eprosima::fastrtps::rtps::ParticipantAuthenticationInfo::AUTHENTICATION_STATUS;
    if (info.status == Status::UNAUTHORIZED_PARTICIPANT) {
      // Fast DDS retries at every announcement of the peer (1 s): one line per peer.
      const std::lock_guard lock(refused_mutex_);
      if (refused_.size() < kMaxRefusedLogged && refused_.insert(info.guid.guidPrefix).second) {
        dds_logger()->warn(
            "security: refused participant {} ({}): authentication failed (its certificate is "
            "missing, expired or not from the identity CA; logged once per participant)",
            to_string(info.guid.guidPrefix), describe_origin(info.guid.guidPrefix));
      }
    } else {
      dds_logger()->debug("security: participant {} authenticated",
                          to_string(info.guid.guidPrefix));
    }
  }

  void on_participant_discovery(
      fdds::DomainParticipant*,
      eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    using Status = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo::DISCOVERY_STATUS;
    ParticipantEvent event;
    event.prefix = info.info.m_guid.guidPrefix;
    event.name = info.info.m_participantName.to_string();
    switch (info.status) {
      case Status::DISCOVERED_PARTICIPANT:
      case Status::CHANGED_QOS_PARTICIPANT:
        event.present = true;
        break;
      case Status::REMOVED_PARTICIPANT:
      case Status::DROPPED_PARTICIPANT:
        event.present = false;
        break;
      default:
        return;
    }
    if (callback_) callback_(event);
  }

  void on_publisher_discovery(fdds::DomainParticipant*,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    using Status = eprosima::fastrtps::rtps::WriterDiscoveryInfo::DISCOVERY_STATUS;
    if (!on_endpoint_) return;
    EndpointEvent event = endpoint_event(info.info, true);
    event.present = info.status != Status::REMOVED_WRITER;
    on_endpoint_(event);
  }

  void on_subscriber_discovery(fdds::DomainParticipant*,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override {
    using Status = eprosima::fastrtps::rtps::ReaderDiscoveryInfo::DISCOVERY_STATUS;
    if (!on_endpoint_) return;
    EndpointEvent event = endpoint_event(info.info, false);
    event.present = info.status != Status::REMOVED_READER;
    on_endpoint_(event);
  }

 private:
  template <class ProxyData>
  static EndpointEvent endpoint_event(const ProxyData& data, bool writer) {
    EndpointEvent event;
    event.guid = data.guid();
    event.topic_name = data.topicName().to_string();
    event.type_name = data.typeName().to_string();
    event.partitions = data.m_qos.m_partition.names();
    event.writer = writer;
    const auto& user_data = data.m_qos.m_userData.data_vec();
    event.user_data.assign(user_data.begin(), user_data.end());
    return event;
  }

  static constexpr std::size_t kMaxRefusedLogged = 4096;

  std::function<void(const ParticipantEvent&)> callback_;
  std::function<void(const EndpointEvent&)> on_endpoint_;
  std::mutex refused_mutex_;
  std::set<eprosima::fastrtps::rtps::GuidPrefix_t> refused_;  // logged already
};

Participant::Participant(const ParticipantConfig& config) : config_(config) {
  load_qos_profiles(config_.qos_file);
  fdds::DomainParticipantQos qos = participant_qos(config_.overrides);
  qos.name(config_.name);
  if (config_.security.enabled) {
    // Fast DDS 2.9 cannot authenticate through a Discovery Server: a secured participant's
    // GUID prefix is derived from its certificate, so the server is not found under its
    // well-known prefix (secured Discovery Servers came with Fast DDS 2.10).
    if (const char* servers = std::getenv("ROS_DISCOVERY_SERVER"); servers && *servers) {
      throw std::runtime_error(
          std::string("DDS Security with ROS_DISCOVERY_SERVER=") + servers +
          ": Fast DDS 2.9 cannot authenticate through a Discovery Server; unset it (simple "
          "discovery) or list the hosts as initial peers in the QoS profile (docs/deploy.md, "
          "\"Security\")");
    }
    security_identity_ = check_security_files(config_.security.files);  // throws SecurityError
    apply_security(qos, config_.security.files);
  }
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  const std::string where = "domain " + std::to_string(config_.domain_id) + ": ";
  if (config_.on_participant || config_.on_endpoint || config_.security.enabled) {
    discovery_listener_ =
        std::make_unique<DiscoveryListener>(config_.on_participant, config_.on_endpoint);
  }
  participant_ =
      &check_created(factory->create_participant(config_.domain_id, qos, discovery_listener_.get(),
                                                 fdds::StatusMask::none()),
                     where + "create_participant");
  register_type_objects();
  try {
    register_uav_id_filter(*participant_);
    for (const TopicId id : kAllTopics) {
      fdds::TypeSupport type = type_support(id);
      const std::string type_name = type.get_type_name();
      check_ok(participant_->register_type(type), where + "register_type " + type_name);
      topics_[index_of(id)] = &check_created(
          participant_->create_topic(topic_name(id), type_name, fdds::TOPIC_QOS_DEFAULT),
          where + "create_topic " + topic_name(id));
    }
    fdds::PublisherQos publisher_qos = fdds::PUBLISHER_QOS_DEFAULT;
    fdds::SubscriberQos subscriber_qos = fdds::SUBSCRIBER_QOS_DEFAULT;
    if (!config_.partition.empty()) {
      publisher_qos.partition().push_back(config_.partition.c_str());
      subscriber_qos.partition().push_back(config_.partition.c_str());
    }
    publisher_ =
        &check_created(participant_->create_publisher(publisher_qos), where + "create_publisher");
    subscriber_ = &check_created(participant_->create_subscriber(subscriber_qos),
                                 where + "create_subscriber");
  } catch (...) {
    delete_all();
    throw;
  }
  dds_logger()->debug("domain={} name={}: participant created, QoS from {}", config_.domain_id,
                      config_.name, config_.qos_file.empty() ? "embedded" : config_.qos_file);
}

Participant::~Participant() {
  delete_all();
}

fdds::Topic& Participant::topic(TopicId id) {
  return *topics_[index_of(id)];
}

fdds::DataWriter& Participant::create_writer(TopicId id, const WriterOptions& options) {
  fdds::DataWriterQos qos = writer_qos(*publisher_, id, config_.overrides);
  if (options.edit_qos) {
    options.edit_qos(qos);
  }
  fdds::DataWriter& writer =
      check_created(publisher_->create_datawriter(&topic(id), qos, options.listener, options.mask),
                    std::string("create_datawriter on ") + topic_name(id));
  const std::lock_guard lock(entities_mutex_);
  writers_.push_back(&writer);
  return writer;
}

fdds::DataReader& Participant::create_reader(TopicId id, const ReaderOptions& options) {
  fdds::DataReaderQos qos =
      reader_qos(*subscriber_, id, config_.overrides, options.profile_variant);
  if (options.edit_qos) {
    options.edit_qos(qos);
  }
  fdds::TopicDescription* description = &topic(id);
  if (options.filtered_topic != nullptr) {
    if (options.filtered_topic->get_related_topic() != &topic(id)) {
      throw std::invalid_argument(std::string("create_datareader on ") + topic_name(id) +
                                  ": the filtered topic is over another topic");
    }
    description = options.filtered_topic;
  }
  fdds::DataReader& reader = check_created(
      subscriber_->create_datareader(description, qos, options.listener, options.mask),
      "create_datareader on " + description->get_name());
  const std::lock_guard lock(entities_mutex_);
  readers_.push_back(&reader);
  return reader;
}

fdds::ContentFilteredTopic& Participant::create_filtered_topic(
    TopicId id, const std::string& name, const std::string& expression,
    const std::vector<std::string>& parameters, const std::string& filter_class) {
  fdds::ContentFilteredTopic* created =
      filter_class.empty()
          ? participant_->create_contentfilteredtopic(name, &topic(id), expression, parameters)
          : participant_->create_contentfilteredtopic(name, &topic(id), expression, parameters,
                                                      filter_class.c_str());
  fdds::ContentFilteredTopic& filtered =
      check_created(created, "create_contentfilteredtopic '" + name + "' on " + topic_name(id) +
                                 " with '" + expression + "'" +
                                 (filter_class.empty() ? "" : " (class " + filter_class + ")"));
  const std::lock_guard lock(entities_mutex_);
  filtered_topics_.push_back(&filtered);
  return filtered;
}

void Participant::delete_writer(fdds::DataWriter& writer) {
  {
    const std::lock_guard lock(entities_mutex_);
    if (!forget(writers_, &writer)) {
      throw std::invalid_argument("delete_writer: not a writer of this participant");
    }
  }
  check_ok(publisher_->delete_datawriter(&writer), "delete_datawriter");
}

void Participant::delete_reader(fdds::DataReader& reader) {
  {
    const std::lock_guard lock(entities_mutex_);
    if (!forget(readers_, &reader)) {
      throw std::invalid_argument("delete_reader: not a reader of this participant");
    }
  }
  check_ok(subscriber_->delete_datareader(&reader), "delete_datareader");
}

void Participant::delete_filtered_topic(fdds::ContentFilteredTopic& filtered_topic) {
  {
    const std::lock_guard lock(entities_mutex_);
    if (!forget(filtered_topics_, &filtered_topic)) {
      throw std::invalid_argument(
          "delete_filtered_topic: not a filtered topic of this participant");
    }
  }
  check_ok(participant_->delete_contentfilteredtopic(&filtered_topic),
           "delete_contentfilteredtopic");
}

// Reverse order of creation, dependents first: readers, writers, filtered topics, subscriber,
// publisher, topics, participant. A destructor cannot throw: failures are logged and the rest
// is still deleted.
void Participant::delete_all() noexcept {
  if (participant_ == nullptr) {
    return;
  }
  const auto log_failure = [this](const eprosima::fastrtps::types::ReturnCode_t& code,
                                  const char* what) {
    if (code == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      return;
    }
    try {
      dds_logger()->error("domain={}: {} failed: {}", config_.domain_id, what,
                          return_code_name(code));
    } catch (...) {  // logging must not end the teardown
    }
  };
  const std::lock_guard lock(entities_mutex_);
  for (auto it = readers_.rbegin(); it != readers_.rend(); ++it) {
    log_failure(subscriber_->delete_datareader(*it), "delete_datareader");
  }
  readers_.clear();
  for (auto it = writers_.rbegin(); it != writers_.rend(); ++it) {
    log_failure(publisher_->delete_datawriter(*it), "delete_datawriter");
  }
  writers_.clear();
  for (auto it = filtered_topics_.rbegin(); it != filtered_topics_.rend(); ++it) {
    log_failure(participant_->delete_contentfilteredtopic(*it), "delete_contentfilteredtopic");
  }
  filtered_topics_.clear();
  if (subscriber_ != nullptr) {
    log_failure(participant_->delete_subscriber(subscriber_), "delete_subscriber");
    subscriber_ = nullptr;
  }
  if (publisher_ != nullptr) {
    log_failure(participant_->delete_publisher(publisher_), "delete_publisher");
    publisher_ = nullptr;
  }
  for (auto it = topics_.rbegin(); it != topics_.rend(); ++it) {
    if (*it != nullptr) {
      log_failure(participant_->delete_topic(*it), "delete_topic");
      *it = nullptr;
    }
  }
  log_failure(eprosima::fastdds::dds::DomainParticipantFactory::get_instance()->delete_participant(
                  participant_),
              "delete_participant");
  participant_ = nullptr;
}

}  // namespace skylink::dds
