// Where the fleet's events go: FleetWriters writes them over the two DataWriters, the unit
// tests record them. The fleet store calls it with no lock of its own held, one event at a
// time per UAV in the order it decided them. Implementations must not call back into the store.
#pragma once

#include "fleet_events.hpp"
#include "skylink/dds/writer_identity.hpp"

namespace skylink::netsvc {

class FleetPublisher {
 public:
  virtual ~FleetPublisher() = default;
  // False when the write failed (already logged).
  virtual bool publish(const FleetEvent& event) = 0;
  // Whether the link_kpi writer is matched with a reader of that GUID's participant. A
  // VOLATILE KPI written before the match never reaches the reader.
  virtual bool kpi_reader_of(const dds::WriterGuid& participant) const = 0;
};

}  // namespace skylink::netsvc
