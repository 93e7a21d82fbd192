#include "segment_flight.hpp"

#include <algorithm>
#include <chrono>
#include <exception>

#include "skylink/netsvc/loggers.hpp"

namespace skylink::netsvc {

SegmentFlight::SegmentFlight(const ServiceConfig& config, FleetStore& store, KpiHold& hold,
                             KpiClock& kpi_clock, LatencyWindow& latency, ChangeNotifier& changes)
    : config_(config),
      hold_deadline_(std::chrono::duration_cast<Clock::duration>(
          std::chrono::duration<double>(config.command_deadline_s))),
      store_(store),
      hold_(hold),
      kpi_clock_(kpi_clock),
      latency_(latency),
      changes_(changes) {}

void SegmentFlight::fly(SegmentTicket ticket, SamplerCache& samplers) {
  DueSegment due{std::move(ticket), {}};
  const SegmentTicket& t = due.ticket;
  try {
    Mission& mission = *t.mission;
    LinkSampler& sampler = samplers.get(t.world, mission.plan().altitude_m);
    // Timed only for service.metrics_listen: no clock reads on the hot path without it.
    const Clock::time_point started = metrics_ != nullptr ? Clock::now() : Clock::time_point{};
    due.flown.segment = mission.fly_segment(t.arm, sampler);
    if (metrics_ != nullptr) {
      metrics_->observe_segment_compute_s(
          std::chrono::duration<double>(Clock::now() - started).count());
    }
    due.flown.next_feasible_arms = mission.feasible_arms();
    const SegmentResult& segment = due.flown.segment;
    logger(kWorkerLog)
        ->trace("uav={} seg={}: flown speed_mps={} duration_s={} rho_d={} ho={}", t.uav_id,
                t.segment_index, segment.speed_mps, segment.duration_s, segment.rho_d,
                segment.ho_count);
  } catch (const std::exception& e) {
    store_.fail_segment(t, e.what());
    return;
  }
  // Realtime: the KPI at the segment's end. A segment of a kept history (a resumed flight)
  // ended duration_s after the agent wrote its command, whatever service flew it then: its
  // KPI comes then, or at once if that is past (late). One whose next command is kept
  // already is not waited for: the agent had its KPI.
  if (config_.clock == ClockMode::realtime && !store_.next_command_kept(t)) {
    const double delay_s = due.flown.segment.duration_s * config_.time_scale;
    const auto after = [](double s) {
      return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
    };
    Clock::time_point at = t.received + after(delay_s);
    if (t.kept) {
      const double system_now_s =
          std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
              .count();
      at = Clock::now() + after(std::max(0.0, t.written_s + delay_s - system_now_s));
    }
    if (kpi_clock_.push(at, due)) return;
    // The KPI clock is flushing (deactivate): the segment is completed now.
  }
  complete(due.ticket, std::move(due.flown));
}

void SegmentFlight::complete(const SegmentTicket& ticket, FlownSegment flown) {
  if (hold_.hold(ticket, flown, Clock::now() + hold_deadline_)) {
    changes_.notify();  // kpis_held
    return;
  }
  if (!store_.complete_segment(ticket, std::move(flown))) return;
  // A KPI held for discovery is not a loop of the service: only this path is timed.
  const auto latency = Clock::now() - ticket.received;
  latency_.add(std::chrono::duration<double, std::milli>(latency).count());
  if (metrics_ != nullptr) metrics_->observe_loop_s(std::chrono::duration<double>(latency).count());
}

void SegmentFlight::complete_released(std::vector<KpiHold::Held> released) {
  for (KpiHold::Held& held : released) {
    store_.complete_segment(held.ticket, std::move(held.flown));
  }
  if (!released.empty()) changes_.notify();
}

void SegmentFlight::release(const dds::WriterGuid& participant, bool batched) {
  complete_released(hold_.release(participant, batched));
}

void SegmentFlight::release_due(Clock::time_point now) {
  std::vector<KpiHold::Held> released = hold_.release_due(now);
  for (const KpiHold::Held& held : released) {
    // No reader of the agent matched within the deadline: the KPI goes out regardless, and
    // the UAV expires after another deadline unless a command comes.
    logger(kRegistryLog)
        ->warn("uav={} seg={}: no link_kpi reader of the agent after {} s; KPI published anyway",
               held.ticket.uav_id, held.ticket.segment_index, config_.command_deadline_s);
  }
  complete_released(std::move(released));
}

void SegmentFlight::release_all() {
  complete_released(hold_.close());
}

}  // namespace skylink::netsvc
