// Compile-time link between a generated DDS type, its PubSubType and its Skylink topic,
// so typed helpers (writers, readers, tests) need only the sample type.
#pragma once

#include <type_traits>
#include <utility>

#include "skylink/batchPubSubTypes.h"
#include "skylink/commandPubSubTypes.h"
#include "skylink/dds/topics.hpp"
#include "skylink/kpiPubSubTypes.h"
#include "skylink/registrationPubSubTypes.h"
#include "skylink/statusPubSubTypes.h"

namespace skylink::dds {

template <class T>
struct TopicTraits;

template <>
struct TopicTraits<msg::Registration> {
  using PubSubType = msg::RegistrationPubSubType;
  static constexpr TopicId topic = TopicId::registration;
};

template <>
struct TopicTraits<msg::RegistrationStatus> {
  using PubSubType = msg::RegistrationStatusPubSubType;
  static constexpr TopicId topic = TopicId::registration_status;
};

template <>
struct TopicTraits<msg::LinkKpi> {
  using PubSubType = msg::LinkKpiPubSubType;
  static constexpr TopicId topic = TopicId::link_kpi;
};

template <>
struct TopicTraits<msg::SpeedCommand> {
  using PubSubType = msg::SpeedCommandPubSubType;
  static constexpr TopicId topic = TopicId::speed_command;
};

template <>
struct TopicTraits<msg::LinkKpiBatch> {
  using PubSubType = msg::LinkKpiBatchPubSubType;
  static constexpr TopicId topic = TopicId::link_kpi_batch;
};

template <>
struct TopicTraits<msg::SpeedCommandBatch> {
  using PubSubType = msg::SpeedCommandBatchPubSubType;
  static constexpr TopicId topic = TopicId::speed_command_batch;
};

// The IDL spells the reason bound as a literal (see status.idl); keep it equal to the constant.
static_assert(std::remove_reference_t<
                  decltype(std::declval<msg::RegistrationStatus&>().reason())>::max_size ==
              msg::MAX_REASON_LENGTH);

}  // namespace skylink::dds
