// Samples for the monitor's tests: writer GUIDs of a "service" and of agents, statuses
// answering a registration writer, and KPIs with the fields the view reads.
#pragma once

#include <cstdint>

#include "skylink/dds/writer_identity.hpp"
#include "skylink/kpiPubSubTypes.h"
#include "skylink/statusPubSubTypes.h"

namespace skylink::monitor::testing {

// A writer of participant `participant` (the first prefix octet), entity `entity`.
inline dds::WriterGuid guid(std::uint8_t participant, std::uint8_t entity) {
  dds::WriterGuid g;
  g.guidPrefix.value[0] = participant;
  g.guidPrefix.value[11] = 0x5a;
  g.entityId.value[3] = entity;
  return g;
}

inline const dds::WriterGuid kService = guid(1, 1);
inline const dds::WriterGuid kOtherService = guid(9, 1);
inline const dds::WriterGuid kOwner = guid(2, 3);     // the owner's registration writer
inline const dds::WriterGuid kStranger = guid(3, 3);  // someone else's

inline msg::RegistrationStatus status(std::uint32_t uav_id, const dds::WriterGuid& registration,
                                      bool accepted, std::uint16_t reason_code = msg::REASON_OK,
                                      const char* reason = "") {
  msg::RegistrationStatus s;
  s.uav_id(uav_id);
  const dds::GuidOctets octets = dds::to_octets(registration);
  for (std::size_t i = 0; i < octets.size(); ++i) s.registration_writer()[i] = octets[i];
  s.accepted(accepted);
  s.reason_code(reason_code);
  s.reason(reason);
  s.segments(accepted ? 40 : 0);
  return s;
}

inline msg::LinkKpi kpi(std::uint32_t uav_id, std::uint32_t segment, double rho_d = 0.0,
                        bool done = false, std::int32_t cell = 7) {
  msg::LinkKpi k;
  k.uav_id(uav_id);
  k.segment_index(segment);
  k.serving_cell(cell);
  k.mean_sinr_dB(-3.0 + segment);
  k.mean_rate_bps(1e5);
  k.rho_d(rho_d);
  k.duration_s(2.0);
  k.distance_m(10.0);
  k.ho_count_total(segment);
  k.done(done);
  return k;
}

}  // namespace skylink::monitor::testing
