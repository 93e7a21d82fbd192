#include "skylink/agent/fleet_agent.hpp"

#include <algorithm>
#include <thread>

#include "fleet_agent_impl.hpp"
#include "skylink/agent/agent_logger.hpp"
#include "skylink/agent/dds_translation.hpp"
#include "skylink/agent/uav_ids.hpp"
#include "skylink/dds/return_code.hpp"

namespace skylink::agent {

// --- FleetAgent ---------------------------------------------------------------------------

FleetAgent::FleetAgent(const AgentProfile& profile, FleetConfig config)
    : impl_(std::make_unique<Impl>(profile, std::move(config))) {}

FleetAgent::~FleetAgent() = default;

void FleetAgent::start() {
  Impl& m = *impl_;
  if (m.started) throw std::logic_error("FleetAgent::start: already started");
  m.started = true;
  const auto t0 = Clock::now();
  // Registrations go out once every service reads them: written earlier, a registration
  // reaches a service only with the TRANSIENT_LOCAL history after the match, later than a copy
  // a participant already matched could make of it (docs/dds.md, "Threat model"). Our
  // writer matching a service's reader is not enough: that reader may not have matched our
  // writer yet. The service's hello (status.idl) says it has. At most timeout_s for a
  // service, then hello_timeout_s for the hellos; the UAVs' silence is counted from t0 either
  // way.
  for (const auto& slot : m.slots) {
    const std::lock_guard lock(slot->mutex);
    slot->last_heard = t0;
  }
  const auto service_deadline =
      t0 + std::chrono::duration_cast<Clock::duration>(
               std::chrono::duration<double>(std::max(m.config.timeout_s, 0.0)));
  {
    // Said every kServiceWaitReport while it lasts: with DDS Security a service is matched
    // only after the authentication handshake, which can take seconds when many processes
    // start at once (docs/performance.md, "DDS Security").
    constexpr auto kServiceWaitReport = std::chrono::seconds(5);
    std::unique_lock lock(m.wake_mutex);
    for (auto report = t0 + kServiceWaitReport;; report += kServiceWaitReport) {
      const auto until = std::min(report, service_deadline);
      if (m.wake.wait_until(lock, until, [&] { return m.stop_requested || m.service_present(); })) {
        break;
      }
      if (until == service_deadline) {
        agent_logger()->warn("uavs={}: no service matched within {:g} s; registering anyway",
                             format_uav_ids(m.config.uav_ids), m.config.timeout_s);
        break;
      }
      agent_logger()->info("uavs={}: no service matched yet after {:.0f} s (waiting up to {:g} s)",
                           format_uav_ids(m.config.uav_ids),
                           std::chrono::duration<double>(Clock::now() - t0).count(),
                           m.config.timeout_s);
    }
  }
  {
    const auto hello_deadline = std::min(
        service_deadline,
        Clock::now() + std::chrono::duration_cast<Clock::duration>(
                           std::chrono::duration<double>(std::max(m.config.hello_timeout_s, 0.0))));
    std::unique_lock lock(m.wake_mutex);
    if (m.service_present() && !m.wake.wait_until(lock, hello_deadline, [&] {
          return m.stop_requested || m.services_heard();
        })) {
      agent_logger()->warn(
          "uavs={}: no hello from the service {} within {:g} s; registering anyway (a "
          "participant that copies registrations could take a uav_id first, docs/dds.md "
          "\"Threat model\")",
          format_uav_ids(m.config.uav_ids), m.services_unheard(), m.config.hello_timeout_s);
    }
  }
  const auto ramp = std::chrono::duration<double>(std::max(m.config.registration_ramp_s, 0.0));
  for (std::size_t k = 0; k < m.slots.size(); ++k) {
    const auto& slot = m.slots[k];
    if (ramp.count() > 0.0) {
      const double share = static_cast<double>(k) / static_cast<double>(m.slots.size());
      std::this_thread::sleep_until(t0 + std::chrono::duration_cast<Clock::duration>(ramp * share));
      if (m.stop_requested) break;
    }
    msg::Registration registration = make_registration(m.profile, slot->agent.uav_id(),
                                                       slot->agent.rd_seed(), m.config.batch_id);
    {
      const std::lock_guard lock(slot->mutex);
      slot->registered_at_s = now_source_s();
    }
    // Without the lock: the answer may come back in this very thread (see Pending).
    const ReturnCode rc = m.registration_writer->write(&registration, fdds::HANDLE_NIL);
    if (rc != ReturnCode::RETCODE_OK) {
      m.with_slot(*slot, [&](Impl::Pending&) {
        slot->agent.fail(FailureKind::internal,
                         std::string("writing the Registration: ") + dds::return_code_name(rc));
      });
    }
  }
  agent_logger()->info("uavs={} policy={} seeds={}..{}: registered, waiting for the service",
                       format_uav_ids(m.config.uav_ids), m.profile.policy.text,
                       m.slots.front()->agent.rd_seed(), m.slots.back()->agent.rd_seed());
}

FleetOutcome FleetAgent::run(const std::function<void(const FleetProgress&)>& progress,
                             std::chrono::milliseconds progress_period) {
  Impl& m = *impl_;
  if (!m.started) throw std::logic_error("FleetAgent::run: start() first");
  // Timeouts are checked a few times per timeout, at most every 250 ms.
  const auto check_period = std::min<Clock::duration>(
      std::chrono::milliseconds(250),
      std::chrono::duration_cast<Clock::duration>(
          std::chrono::duration<double>(std::max(m.config.timeout_s / 8.0, 0.001))));
  auto next_progress = Clock::now();
  while (!m.stop_requested && m.terminal < m.slots.size()) {
    std::uint64_t seen;
    {
      const std::lock_guard lock(m.wake_mutex);
      seen = m.wake_epoch;
    }
    m.flush_deferred();
    m.flush_held_answers();
    m.flush_held_restarts();
    m.check_timeouts();
    const auto now = Clock::now();
    if (progress && now >= next_progress) {
      progress(this->progress());
      next_progress = now + progress_period;
    }
    auto until = now + check_period;
    if (progress) until = std::min(until, next_progress);
    std::unique_lock lock(m.wake_mutex);
    m.wake.wait_until(lock, until, [&] {
      return m.wake_epoch != seen || m.stop_requested || m.terminal >= m.slots.size();
    });
  }

  FleetOutcome outcome;
  if (m.stop_requested) {
    m.stopping = true;
    outcome.interrupted = true;
    outcome.signal = m.stop_signal;
    for (const auto& slot : m.slots) {
      m.with_slot(*slot, [&](Impl::Pending&) {
        slot->agent.fail(FailureKind::interrupted,
                         "stopped (signal " + std::to_string(outcome.signal) + ")");
      });
    }
  }
  if (progress) progress(this->progress());
  for (const auto& slot : m.slots) {
    const std::lock_guard lock(slot->mutex);
    const std::uint32_t id = slot->agent.uav_id();
    if (slot->agent.state() == UavState::done) {
      outcome.done.push_back(id);
    } else {
      outcome.failed.push_back(id);
      if (slot->agent.failure().kind == FailureKind::timed_out) outcome.timed_out.push_back(id);
    }
  }
  return outcome;
}

void FleetAgent::stop(int signal) {
  impl_->stop_signal = signal;
  impl_->stop_requested = true;
  impl_->notify();
}

FleetProgress FleetAgent::progress() const {
  FleetProgress p;
  p.uavs = impl_->slots.size();
  for (const auto& slot : impl_->slots) {
    const std::lock_guard lock(slot->mutex);
    switch (slot->agent.state()) {
      case UavState::waiting:
        ++p.waiting;
        break;
      case UavState::registered:
        ++p.registered;
        break;
      case UavState::flying:
        ++p.flying;
        break;
      case UavState::done:
        ++p.done;
        break;
      case UavState::failed:
        ++p.failed;
        break;
    }
    p.segments_done += slot->agent.segments_done();
    p.segments_planned += slot->agent.segments_planned();
  }
  return p;
}

FleetCounters FleetAgent::counters() const {
  const Impl& m = *impl_;
  FleetCounters c;
  c.kpi_samples = m.kpi_samples;
  c.kpi_foreign = m.kpi_foreign;
  c.kpi_ignored = m.kpi_ignored;
  c.status_samples = m.status_samples;
  c.status_foreign = m.status_foreign;
  c.status_stale = m.status_stale;
  c.commands = m.commands;
  c.commands_deferred = m.commands_deferred;
  c.status_not_ours = m.status_not_ours;
  c.status_impostor = m.status_impostor;
  c.kpi_impostor = m.kpi_impostor;
  c.restarts_held = m.restarts_held;
  c.resumes = m.resumes;
  c.kpis_held_for_resume = m.kpis_held_for_resume;
  c.hellos = m.hellos;
  c.kpi_batches = m.kpi_batches;
  c.kpi_batches_foreign = m.kpi_batches_foreign;
  c.command_batches = m.command_batches;
  return c;
}

std::vector<UavResult> FleetAgent::results() const {
  std::vector<UavResult> out;
  out.reserve(impl_->slots.size());
  for (const auto& slot : impl_->slots) {
    const std::lock_guard lock(slot->mutex);
    const UavAgent& a = slot->agent;
    out.push_back({a.uav_id(), a.rd_seed(), a.state(), a.failure(), a.run(), a.segments_planned(),
                   a.flight_wall_s(), slot->accepted_once, slot->longest_kpi_gap_s,
                   slot->longest_gap_segment, slot->resumes});
  }
  return out;
}

const FleetConfig& FleetAgent::config() const {
  return impl_->config;
}

dds::Participant& FleetAgent::participant() {
  return *impl_->participant;
}
}  // namespace skylink::agent
