// What the fleet registry writes: statuses and KPIs, and the disposal of a UAV's instances.
// FleetWriters implements it over the two DataWriters; the registry calls it while holding its
// lock, so every write about one UAV goes out in the order the registry decided it.
// Implementations must not call back into the registry.
#pragma once

#include <cstdint>

#include "skylink/dds/writer_identity.hpp"
#include "skylink/kpiPubSubTypes.h"
#include "skylink/statusPubSubTypes.h"

namespace skylink::netsvc {

class FleetPublisher {
 public:
  virtual ~FleetPublisher() = default;
  // False when the write failed (already logged).
  virtual bool publish_status(const msg::RegistrationStatus& status) = 0;
  virtual bool publish_kpi(const msg::LinkKpi& kpi) = 0;
  // Unregisters (and so disposes) the UAV's instance on that topic.
  virtual void dispose_status(std::uint32_t uav_id) = 0;
  virtual void dispose_kpi(std::uint32_t uav_id) = 0;
  // Whether the link_kpi writer is matched with a reader of that GUID's participant. A
  // VOLATILE KPI written before the match never reaches the reader.
  virtual bool kpi_reader_of(const dds::WriterGuid& participant) const = 0;
};

}  // namespace skylink::netsvc
