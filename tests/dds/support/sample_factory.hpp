// Samples with every field set to a distinct, non-default value, so that a round trip that
// drops or swaps a field fails the comparison.
#pragma once

#include <cstdint>

#include "skylink/commandPubSubTypes.h"
#include "skylink/kpiPubSubTypes.h"
#include "skylink/registrationPubSubTypes.h"
#include "skylink/statusPubSubTypes.h"

namespace skylink::dds::testing {

msg::Registration make_registration(std::uint32_t uav_id);
msg::RegistrationStatus make_status(std::uint32_t uav_id);
msg::LinkKpi make_kpi(std::uint32_t uav_id, std::uint32_t segment_index);
msg::SpeedCommand make_command(std::uint32_t uav_id, std::uint32_t segment_index);

// make_<type>(uav_id) for generic tests.
template <class T>
T make_sample(std::uint32_t uav_id);
template <>
inline msg::Registration make_sample(std::uint32_t uav_id) {
  return make_registration(uav_id);
}
template <>
inline msg::RegistrationStatus make_sample(std::uint32_t uav_id) {
  return make_status(uav_id);
}
template <>
inline msg::LinkKpi make_sample(std::uint32_t uav_id) {
  return make_kpi(uav_id, 7);
}
template <>
inline msg::SpeedCommand make_sample(std::uint32_t uav_id) {
  return make_command(uav_id, 7);
}

}  // namespace skylink::dds::testing
