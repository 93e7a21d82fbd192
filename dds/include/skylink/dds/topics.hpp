// The six Skylink topics and their names. All names live under one prefix so that a domain
// shared with other applications keeps Skylink's traffic apart (docs/dds.md lists them).
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

namespace skylink::dds {

enum class TopicId : std::uint8_t {
  registration,         // agent -> service, msg::Registration
  registration_status,  // service -> agent, msg::RegistrationStatus
  link_kpi,             // service -> agent, msg::LinkKpi
  speed_command,        // agent -> service, msg::SpeedCommand
  // Batched delivery (batch.idl), for the UAVs registered with a batch_id:
  link_kpi_batch,       // service -> agent, msg::LinkKpiBatch
  speed_command_batch,  // agent -> service, msg::SpeedCommandBatch
};

inline constexpr std::array<TopicId, 6> kAllTopics{
    TopicId::registration,  TopicId::registration_status, TopicId::link_kpi,
    TopicId::speed_command, TopicId::link_kpi_batch,      TopicId::speed_command_batch};

inline constexpr std::string_view kTopicPrefix = "skylink/";
inline constexpr const char* kRegistrationTopic = "skylink/registration";
inline constexpr const char* kRegistrationStatusTopic = "skylink/registration_status";
inline constexpr const char* kLinkKpiTopic = "skylink/link_kpi";
inline constexpr const char* kSpeedCommandTopic = "skylink/speed_command";
inline constexpr const char* kLinkKpiBatchTopic = "skylink/link_kpi_batch";
inline constexpr const char* kSpeedCommandBatchTopic = "skylink/speed_command_batch";

constexpr const char* topic_name(TopicId id) {
  switch (id) {
    case TopicId::registration:
      return kRegistrationTopic;
    case TopicId::registration_status:
      return kRegistrationStatusTopic;
    case TopicId::link_kpi:
      return kLinkKpiTopic;
    case TopicId::speed_command:
      return kSpeedCommandTopic;
    case TopicId::link_kpi_batch:
      return kLinkKpiBatchTopic;
    case TopicId::speed_command_batch:
      return kSpeedCommandBatchTopic;
  }
  return "";
}

// The topic's short name without the prefix, e.g. "link_kpi"; used to build profile names.
constexpr std::string_view topic_short_name(TopicId id) {
  return std::string_view(topic_name(id)).substr(kTopicPrefix.size());
}

}  // namespace skylink::dds
