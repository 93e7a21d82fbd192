// Where the fleet's events go: FleetWriters writes them over its DataWriters, the unit
// tests record them. The fleet store calls it with no lock of its own held, one event at a
// time per UAV in the order it decided them. Implementations must not call back into the store.
#pragma once

#include <cstddef>

#include "fleet_events.hpp"
#include "skylink/dds/writer_identity.hpp"

namespace skylink::netsvc {

class FleetPublisher {
 public:
  virtual ~FleetPublisher() = default;
  // False when the write failed (already logged).
  virtual bool publish(const FleetEvent& event) = 0;
  // Whether the link_kpi writer (`batched`: the link_kpi_batch writer) is matched with a
  // reader of that GUID's participant. A VOLATILE KPI written before the match never reaches
  // the reader.
  virtual bool kpi_reader_of(const dds::WriterGuid& participant, bool batched) const = 0;
  // `commands` accepted entries of a SpeedCommandBatch of `batch`: their KPIs are expected
  // (the batch is flushed once they are all out, kpi_batcher.hpp).
  virtual void expect_batch_kpis(const BatchKey& batch, std::size_t commands) = 0;
};

}  // namespace skylink::netsvc
