// QoS comes from the profiles XML (deploy/config/skylink_qos.xml), applied by profile name.
// The few settings that Fast DDS 2.9 cannot read from XML are C++ overrides (QosOverrides).
#pragma once

#include <cstddef>
#include <cstdint>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "skylink/dds/topics.hpp"

namespace skylink::dds {

inline constexpr const char* kParticipantProfile = "skylink_participant";

// "skylink_<topic>_writer" / "skylink_<topic>_reader", e.g. "skylink_link_kpi_writer".
std::string writer_profile(TopicId id);
std::string reader_profile(TopicId id);

// The copy of skylink_qos.xml compiled into the library, used when no file is given.
std::string_view embedded_qos_xml();

// Loads the Skylink profiles once per process. A non-empty xml_file is loaded with
// DomainParticipantFactory::load_XML_profiles_file (Fast DDS ignores a file it already
// parsed). An empty xml_file loads the embedded copy unless the profiles are already known
// (for instance from FASTRTPS_DEFAULT_PROFILES_FILE). Throws std::runtime_error if Fast DDS
// refuses the XML, or if a file is asked for after the embedded copy was loaded (the two
// would define the same profile names, which Fast DDS rejects).
void load_qos_profiles(const std::string& xml_file);

// A Fast DDS flow controller: at most max_bytes_per_period bytes every period_ms, shared by
// every ASYNCHRONOUS writer of the participant. Flow controllers can only be set in C++ in 2.9.
struct FlowLimit {
  std::int32_t max_bytes_per_period = 0;  // [B] 0 = unlimited
  std::uint64_t period_ms = 100;          // [ms]
};

inline constexpr const char* kFlowControllerName = "skylink_flow";

// C++ overrides on top of the XML profiles; unset members leave the profile as it is.
// Samples per UAV a resuming service's command reader keeps: a flight's history comes in one
// burst (QosOverrides::command_history).
inline constexpr std::int32_t kResumeReaderDepth = 256;

struct QosOverrides {
  // Fleet size for every keyed endpoint: max_instances = fleet_size and max_samples =
  // fleet_size * history depth, on writers and readers alike.
  std::optional<std::int32_t> fleet_size;
  // Flow controller for the ASYNCHRONOUS writers (link_kpi and speed_command in the XML).
  std::optional<FlowLimit> flow_limit;
  // writer_resource_limits.reader_filters_allocation.maximum of the link_kpi and
  // link_kpi_batch writers: how many ContentFilteredTopic readers they filter for (Fast DDS
  // default 32; readers past that filter for themselves). Not readable from XML in 2.9.
  std::optional<std::size_t> kpi_filtered_readers_max;
  // UDPv4 only: no shared-memory transport, so that processes on one machine talk as if on
  // different hosts (network namespaces share /dev/shm).
  bool udp_only = false;
  // Resume (docs/dds.md, "When the service restarts"): speed_command writers keep each
  // flight's commands (TRANSIENT_LOCAL, KEEP_LAST of this depth: the mission's segments)
  // and the service's command readers ask for them (TRANSIENT_LOCAL, up to
  // kResumeReaderDepth per UAV). Off in the profiles: it costs the fleet throughput (docs/
  // performance.md), and a TRANSIENT_LOCAL reader matches no VOLATILE writer, so the service
  // and every agent must agree.
  std::optional<std::int32_t> command_history;
  // With command_history, on the writer: the UAVs whose commands it keeps (an agent process's
  // fleet). The writer then allocates their whole history up front (allocated_samples =
  // uavs * depth). Fast DDS 2.9 sizes each matched reader's list of the writer's changes
  // (ReaderProxy) at allocated_samples and grows it one entry at a time past that, so a
  // reader that matches a kept history of n commands (a restarted service, a standby)
  // cost O(n^2) copies under the participant's discovery lock: 12,500 commands an agent
  // process stalled it for tens of seconds and the service expired its UAVs.
  std::optional<std::int32_t> command_history_uavs;
};

// Participant QoS from kParticipantProfile plus the flow controller and transport overrides.
// The profiles must be loaded (load_qos_profiles). Throws std::runtime_error.
eprosima::fastdds::dds::DomainParticipantQos participant_qos(const QosOverrides& overrides);

// Endpoint QoS from the topic's profile plus the overrides. Throws std::runtime_error if the
// profile is unknown.
eprosima::fastdds::dds::DataWriterQos writer_qos(eprosima::fastdds::dds::Publisher& publisher,
                                                 TopicId id, const QosOverrides& overrides);
// `variant` names a variant profile "skylink_<topic>_reader_<variant>" (kShardVariant).
eprosima::fastdds::dds::DataReaderQos reader_qos(eprosima::fastdds::dds::Subscriber& subscriber,
                                                 TopicId id, const QosOverrides& overrides,
                                                 const std::string& variant = {});

// The readers of a service that flies only a range of uav_ids (skylink_qos.xml, "Shards").
inline constexpr const char* kShardVariant = "shard";

}  // namespace skylink::dds
