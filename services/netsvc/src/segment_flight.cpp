#include "segment_flight.hpp"

#include <chrono>
#include <exception>

#include "skylink/dds/kpi_translation.hpp"
#include "skylink/netsvc/loggers.hpp"

namespace skylink::netsvc {

void SegmentFlight::fly(const SegmentTicket& ticket, SamplerCache& samplers) {
  msg::LinkKpi kpi;
  std::vector<std::size_t> next_arms;
  try {
    Mission& mission = *ticket.mission;
    const MissionPlan& plan = mission.plan();
    LinkSampler& sampler = samplers.get(ticket.world, plan.altitude_m);
    const SegmentResult segment = mission.fly_segment(ticket.arm, sampler);
    next_arms = mission.feasible_arms();
    kpi = dds::to_dds_kpi(ticket.uav_id, segment, plan.altitude_m,
                          dds::next_speed_range(plan.speeds_mps, next_arms));
    logger(kWorkerLog)
        ->trace("uav={} seg={}: flown speed_mps={} duration_s={} rho_d={} ho={}", ticket.uav_id,
                ticket.segment_index, segment.speed_mps, segment.duration_s, segment.rho_d,
                segment.ho_count);
  } catch (const std::exception& e) {
    registry_.fail_segment(ticket, e.what());
    return;
  }
  auto publish = [this, ticket, kpi, next_arms] {
    // A KPI held for discovery is not a loop of the service: it is not timed.
    if (!registry_.complete_segment(ticket, kpi, next_arms)) return;
    const auto latency = std::chrono::steady_clock::now() - ticket.received;
    latency_.add(std::chrono::duration<double, std::milli>(latency).count());
  };
  if (config_.clock == ClockMode::realtime) {
    const auto delay = std::chrono::duration<double>(kpi.duration_s() * config_.time_scale);
    const auto due =
        ticket.received + std::chrono::duration_cast<std::chrono::steady_clock::duration>(delay);
    if (timer_.schedule(due, publish)) return;
    // The timer is flushing (shutdown): the segment in flight is published now.
  }
  publish();
}

}  // namespace skylink::netsvc
