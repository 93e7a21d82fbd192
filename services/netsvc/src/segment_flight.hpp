// A segment's way from an accepted command to its published KPI. A worker flies it with core
// (Mission::fly_segment); it is completed now (lockstep) or duration_s * time_scale seconds
// after the command arrived (realtime, on the KPI clock's thread). Completing holds the KPI
// while the agent's link_kpi reader is not matched (kpi_hold.hpp), else the store moves the
// record on and publishes it.
#pragma once

#include "counters.hpp"
#include "due_queue.hpp"
#include "fleet_store.hpp"
#include "kpi_hold.hpp"
#include "latency_window.hpp"
#include "sampler_cache.hpp"
#include "service_metrics.hpp"
#include "skylink/netsvc/service_config.hpp"

namespace skylink::netsvc {

// A flown segment waiting for its realtime publication.
struct DueSegment {
  SegmentTicket ticket;
  FlownSegment flown;
};
using KpiClock = DueQueue<DueSegment>;

class SegmentFlight {
 public:
  using Clock = std::chrono::steady_clock;

  SegmentFlight(const ServiceConfig& config, FleetStore& store, KpiHold& hold, KpiClock& kpi_clock,
                LatencyWindow& latency, ChangeNotifier& changes);

  // On a worker.
  void fly(SegmentTicket ticket, SamplerCache& samplers);
  // The histograms of service.metrics_listen; nullptr (the default) = none. Set before the
  // workers start.
  void set_metrics(ServiceMetrics* metrics) { metrics_ = metrics; }
  // The flown segment's end: held for discovery, or completed and its KPI published.
  void complete(const SegmentTicket& ticket, FlownSegment flown);

  // Completes the segments held for that participant (its first link_kpi reader matched;
  // `batched`: its first link_kpi_batch reader, for the batched UAVs' segments).
  void release(const dds::WriterGuid& participant, bool batched);
  // Completes the held segments whose deadline (command_deadline_s) passed: their KPIs go
  // out regardless.
  void release_due(Clock::time_point now);
  // Completes every held segment and holds none from now on (deactivate).
  void release_all();

 private:
  void complete_released(std::vector<KpiHold::Held> released);

  ServiceConfig config_;
  Clock::duration hold_deadline_;
  FleetStore& store_;
  KpiHold& hold_;
  KpiClock& kpi_clock_;
  LatencyWindow& latency_;
  ServiceMetrics* metrics_ = nullptr;
  ChangeNotifier& changes_;
};

}  // namespace skylink::netsvc
