// A worker's job for one accepted command: fly the segment with core (Mission::fly_segment),
// build its LinkKpi, and publish it now (lockstep) or duration_s * time_scale seconds after
// the command arrived (realtime, through the timer thread).
#pragma once

#include "fleet_registry.hpp"
#include "latency_window.hpp"
#include "sampler_cache.hpp"
#include "skylink/netsvc/service_config.hpp"
#include "timer_thread.hpp"

namespace skylink::netsvc {

class SegmentFlight {
 public:
  SegmentFlight(const ServiceConfig& config, FleetRegistry& registry, TimerThread& timer,
                LatencyWindow& latency)
      : config_(config), registry_(registry), timer_(timer), latency_(latency) {}

  void fly(const SegmentTicket& ticket, SamplerCache& samplers);

 private:
  ServiceConfig config_;
  FleetRegistry& registry_;
  TimerThread& timer_;
  LatencyWindow& latency_;
};

}  // namespace skylink::netsvc
