// What the fleet decides to publish, in core terms: statuses, KPIs and the disposal of a UAV's
// instances. The fleet store queues them per UAV in decision order; FleetWriters translates
// them into RegistrationStatus, LinkKpi and LinkKpiBatch samples at the DDS edge.
#pragma once

#include <cstdint>
#include <string>
#include <variant>

#include "skylink/dds/writer_identity.hpp"
#include "skylink/mission/segment_result.hpp"

namespace skylink::netsvc {

// The batch a UAV registered in (Registration::batch_id, batch.idl) and the participant that
// registered it: the key of its LinkKpiBatch instance. batch_id 0: the per-UAV topics.
struct BatchKey {
  std::uint32_t batch_id = 0;
  eprosima::fastrtps::rtps::GuidPrefix_t owner;
  bool batched() const { return batch_id != 0; }
  friend bool operator<(const BatchKey& a, const BatchKey& b) {
    return a.batch_id != b.batch_id ? a.batch_id < b.batch_id : a.owner < b.owner;
  }
  friend bool operator==(const BatchKey& a, const BatchKey& b) {
    return a.batch_id == b.batch_id && a.owner == b.owner;
  }
};

// Statuses go to the instance of (uav_id, registration_writer): the DataWriter whose
// registration they answer (status.idl).

// A registration accepted (or answered again): the echo of the mission that will be flown.
struct StatusAccepted {
  std::uint32_t uav_id = 0;
  dds::WriterGuid registration_writer;
  std::uint32_t segments = 0;
  double v_min_mps = 0.0;
  double v_max_mps = 0.0;
  double v_step_mps = 0.0;
};

// A registration rejected, or the end of a flight (REASON_EXPIRED, REASON_INTERNAL_ERROR).
struct StatusRejected {
  std::uint32_t uav_id = 0;
  dds::WriterGuid registration_writer;
  std::uint16_t reason_code = 0;  // msg::REASON_*
  std::string reason;             // whole; the DDS edge cuts it to the IDL bound
};

// A flown segment's KPI, with the feasible speed range of the next segment ({0, 0} when done).
struct SegmentKpi {
  std::uint32_t uav_id = 0;
  SegmentResult segment;
  double altitude_m = 0.0;
  double next_v_lo_mps = 0.0;
  double next_v_hi_mps = 0.0;
  BatchKey batch;            // batched: gathered into the batch's LinkKpiBatch
  bool joins_batch = false;  // batched: the UAV's first KPI (it joins the batch instance)
};

// A status instance, or the UAV's KPI instance, is disposed (unregistered).
struct StatusDisposed {
  std::uint32_t uav_id = 0;
  dds::WriterGuid registration_writer;
};
// Batched: the UAV leaves its batch; the batch instance is disposed with its last UAV.
struct KpiDisposed {
  std::uint32_t uav_id = 0;
  BatchKey batch;
};
// A batched UAV's segment that was expected (its command accepted) gives no KPI: it failed.
struct BatchKpiSkipped {
  std::uint32_t uav_id = 0;
  BatchKey batch;
};

using FleetEvent = std::variant<StatusAccepted, StatusRejected, SegmentKpi, StatusDisposed,
                                KpiDisposed, BatchKpiSkipped>;

}  // namespace skylink::netsvc
