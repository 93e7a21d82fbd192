#include "skylink/dds/qos_profiles.hpp"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>

#include <algorithm>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/rtps/flowcontrol/FlowControllerDescriptor.hpp>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "skylink/dds/dds_logger.hpp"
#include "skylink/dds/return_code.hpp"

namespace skylink::dds {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

std::string writer_profile(TopicId id) {
  return "skylink_" + std::string(topic_short_name(id)) + "_writer";
}

std::string reader_profile(TopicId id) {
  return "skylink_" + std::string(topic_short_name(id)) + "_reader";
}

namespace {

enum class LoadedFrom { nothing, embedded, file };

bool profiles_known() {
  fdds::DomainParticipantQos qos;
  return fdds::DomainParticipantFactory::get_instance()->get_participant_qos_from_profile(
             kParticipantProfile, qos) == ReturnCode_t::RETCODE_OK;
}

// Every keyed endpoint is sized for the fleet; KEEP_LAST keeps `depth` samples per UAV. A
// profile without an instance bound (max_instances 0: a shard's readers) stays unbounded.
void apply_fleet_size(fdds::ResourceLimitsQosPolicy& limits, const fdds::HistoryQosPolicy& history,
                      std::int32_t fleet_size) {
  if (fleet_size <= 0) {
    throw std::runtime_error("QoS override fleet_size must be positive, got " +
                             std::to_string(fleet_size));
  }
  if (limits.max_instances <= 0) return;
  const std::int32_t per_instance =
      history.kind == fdds::KEEP_LAST_HISTORY_QOS ? history.depth : limits.max_samples_per_instance;
  const std::int64_t max_samples = std::int64_t{fleet_size} * per_instance;
  if (max_samples > std::numeric_limits<std::int32_t>::max()) {
    throw std::runtime_error("QoS override fleet_size " + std::to_string(fleet_size) +
                             " times history depth " + std::to_string(per_instance) +
                             " overflows max_samples");
  }
  limits.max_instances = fleet_size;
  limits.max_samples_per_instance = per_instance;
  limits.max_samples = static_cast<std::int32_t>(max_samples);
  if (limits.allocated_samples > limits.max_samples) {
    limits.allocated_samples = limits.max_samples;
  }
}

}  // namespace

void load_qos_profiles(const std::string& xml_file) {
  static std::mutex mutex;
  static LoadedFrom loaded = LoadedFrom::nothing;
  const std::lock_guard lock(mutex);
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  if (!xml_file.empty()) {
    if (loaded == LoadedFrom::embedded) {
      throw std::runtime_error("QoS profiles file '" + xml_file +
                               "': this process already loaded the embedded profiles; give the "
                               "same QoS file to every participant of a process");
    }
    check_ok(factory->load_XML_profiles_file(xml_file),
             "load QoS profiles file '" + xml_file + "'");
    loaded = LoadedFrom::file;
    if (!profiles_known()) {
      throw std::runtime_error("QoS profiles file '" + xml_file + "' has no profile '" +
                               kParticipantProfile + "'");
    }
    return;
  }
  if (loaded != LoadedFrom::nothing || profiles_known()) {
    return;
  }
  const std::string_view xml = embedded_qos_xml();
  check_ok(factory->load_XML_profiles_string(xml.data(), xml.size()),
           "load the embedded QoS profiles");
  loaded = LoadedFrom::embedded;
  dds_logger()->debug("QoS profiles: embedded skylink_qos.xml loaded");
}

fdds::DomainParticipantQos participant_qos(const QosOverrides& overrides) {
  fdds::DomainParticipantQos qos;
  check_ok(fdds::DomainParticipantFactory::get_instance()->get_participant_qos_from_profile(
               kParticipantProfile, qos),
           std::string("participant QoS profile '") + kParticipantProfile + "'");
  if (overrides.flow_limit) {
    auto controller = std::make_shared<eprosima::fastdds::rtps::FlowControllerDescriptor>();
    controller->name = kFlowControllerName;  // a string literal: outlives the QoS
    controller->max_bytes_per_period = overrides.flow_limit->max_bytes_per_period;
    controller->period_ms = overrides.flow_limit->period_ms;
    qos.flow_controllers().push_back(controller);
  }
  if (overrides.udp_only) {
    qos.transport().use_builtin_transports = false;
    qos.transport().user_transports.push_back(
        std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());
  }
  return qos;
}

fdds::DataWriterQos writer_qos(fdds::Publisher& publisher, TopicId id,
                               const QosOverrides& overrides) {
  fdds::DataWriterQos qos;
  const std::string profile = writer_profile(id);
  check_ok(publisher.get_datawriter_qos_from_profile(profile, qos),
           "DataWriter QoS profile '" + profile + "'");
  if (overrides.command_history && id == TopicId::speed_command) {
    const std::int32_t depth = *overrides.command_history;
    if (depth < 1) {
      throw std::runtime_error("QoS override command_history must be positive, got " +
                               std::to_string(depth));
    }
    qos.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
    qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
    qos.history().depth = depth;
    qos.resource_limits().max_samples_per_instance = depth;
    const std::int32_t instances = qos.resource_limits().max_instances;
    qos.resource_limits().max_samples = instances > 0 ? instances * depth : 0;
    if (overrides.command_history_uavs) {
      const std::int64_t uavs = *overrides.command_history_uavs;
      if (uavs < 1) {
        throw std::runtime_error("QoS override command_history_uavs must be positive, got " +
                                 std::to_string(uavs));
      }
      std::int64_t allocated = uavs * depth;
      if (qos.resource_limits().max_samples > 0) {
        allocated = std::min<std::int64_t>(allocated, qos.resource_limits().max_samples);
      }
      if (allocated > std::numeric_limits<std::int32_t>::max()) {
        throw std::runtime_error("QoS override command_history_uavs " + std::to_string(uavs) +
                                 " times depth " + std::to_string(depth) + " overflows");
      }
      qos.resource_limits().allocated_samples = static_cast<std::int32_t>(allocated);
    }
  }
  if (overrides.fleet_size) {
    apply_fleet_size(qos.resource_limits(), qos.history(), *overrides.fleet_size);
  }
  if (overrides.flow_limit) {
    // A flow controller only acts on asynchronous writers (Fast DDS 2.9): a limit asked for
    // makes every writer asynchronous rather than leave the synchronous ones unlimited.
    qos.publish_mode().kind = fdds::ASYNCHRONOUS_PUBLISH_MODE;
    qos.publish_mode().flow_controller_name = kFlowControllerName;
  }
  if (id == TopicId::registration || id == TopicId::speed_command) {
    // The agents' writers leave the filtering to the readers (the service shards): a sample
    // is sent to every shard and dropped by those it is not for. With writer-side filtering
    // every sample of an agent process is irrelevant to one shard, and Fast DDS 2.9 then
    // had that shard's reader count samples as lost, UAVs expire and, with a 100 ms
    // heartbeat, the writer spin in its GAP building (docs/dds.md "Shards").
    qos.writer_resource_limits().reader_filters_allocation =
        eprosima::fastrtps::ResourceLimitedContainerConfig::fixed_size_configuration(0);
  }
  if (overrides.kpi_filtered_readers_max &&
      (id == TopicId::link_kpi || id == TopicId::link_kpi_batch)) {
    auto& filters = qos.writer_resource_limits().reader_filters_allocation;
    filters.maximum = *overrides.kpi_filtered_readers_max;
    if (filters.initial > filters.maximum) {
      filters.initial = filters.maximum;
    }
  }
  return qos;
}

fdds::DataReaderQos reader_qos(fdds::Subscriber& subscriber, TopicId id,
                               const QosOverrides& overrides, const std::string& variant) {
  fdds::DataReaderQos qos;
  const std::string profile = reader_profile(id) + (variant.empty() ? "" : "_" + variant);
  check_ok(subscriber.get_datareader_qos_from_profile(profile, qos),
           "DataReader QoS profile '" + profile + "'");
  if (overrides.command_history && id == TopicId::speed_command) {
    qos.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
    if (qos.history().kind == fdds::KEEP_LAST_HISTORY_QOS) qos.history().depth = kResumeReaderDepth;
    qos.resource_limits().max_samples_per_instance = kResumeReaderDepth;
    if (qos.resource_limits().max_samples > 0) {
      qos.resource_limits().max_samples = qos.resource_limits().max_instances * kResumeReaderDepth;
    }
  }
  if (overrides.fleet_size) {
    apply_fleet_size(qos.resource_limits(), qos.history(), *overrides.fleet_size);
  }
  return qos;
}

}  // namespace skylink::dds
