#include "skylink/agent/uav_agent.hpp"

#include <cmath>
#include <stdexcept>

#include "skylink/agent/agent_logger.hpp"
#include "skylink/dds/kpi_translation.hpp"
#include "skylink/mobility/speed_profile.hpp"

namespace skylink::agent {
const char* to_string(UavState state) {
  switch (state) {
    case UavState::waiting:
      return "waiting";
    case UavState::registered:
      return "registered";
    case UavState::flying:
      return "flying";
    case UavState::done:
      return "done";
    case UavState::failed:
      return "failed";
  }
  return "?";
}

const char* to_string(FailureKind kind) {
  switch (kind) {
    case FailureKind::none:
      return "none";
    case FailureKind::rejected:
      return "rejected";
    case FailureKind::expired:
      return "expired";
    case FailureKind::timed_out:
      return "timed_out";
    case FailureKind::protocol:
      return "protocol";
    case FailureKind::interrupted:
      return "interrupted";
    case FailureKind::internal:
      return "internal";
  }
  return "?";
}

UavAgent::UavAgent(std::uint32_t uav_id, std::uint64_t rd_seed, const AgentProfile& profile)
    : uav_id_(uav_id),
      rd_seed_(rd_seed),
      profile_(profile),
      segments_(static_cast<std::size_t>(profile.scenario.mission.segments)) {
  empty_run_.policy = profile_.policy.text;
  empty_run_.seed = rd_seed_;
}

std::optional<std::string> UavAgent::echo_mismatch(const msg::RegistrationStatus& status) const {
  const UavConfig& uav = profile_.scenario.uav;
  if (status.segments() != segments_ || status.v_min_mps() != uav.v_min_mps ||
      status.v_max_mps() != uav.v_max_mps || status.v_step_mps() != uav.v_step_mps) {
    return "status echo segments=" + std::to_string(status.segments()) +
           " v=" + std::to_string(status.v_min_mps()) + ".." + std::to_string(status.v_max_mps()) +
           " step " + std::to_string(status.v_step_mps()) + " differs from the registration (" +
           std::to_string(segments_) + ", " + std::to_string(uav.v_min_mps) + ".." +
           std::to_string(uav.v_max_mps) + " step " + std::to_string(uav.v_step_mps) + ")";
  }
  return std::nullopt;
}

std::optional<SpeedChoice> UavAgent::on_status(const msg::RegistrationStatus& status) {
  if (is_terminal(state_)) return std::nullopt;
  if (!status.accepted()) {
    // The host passes only answers to this process's registration, from its service
    // (fleet_agent_impl.cpp). Once accepted, only an answer about this UAV's own flight
    // (expired, internal error) ends it; any other rejection (a conflicting re-registration)
    // leaves the flight as it is.
    const std::uint16_t code = status.reason_code();
    const bool about_our_flight = code == msg::REASON_EXPIRED ||
                                  code == msg::REASON_INTERNAL_ERROR ||
                                  code == msg::REASON_RESUME_CONFLICT;
    if (state_ != UavState::waiting && !about_our_flight) {
      agent_logger()->warn(
          "uav={}: ignoring a rejection (code={} {}) of a later registration "
          "for this uav_id; this UAV keeps flying",
          uav_id_, code, status.reason().to_string());
      return std::nullopt;
    }
    const FailureKind kind =
        code == msg::REASON_EXPIRED ? FailureKind::expired : FailureKind::rejected;
    fail(kind, status.reason().to_string(), code);
    return std::nullopt;
  }
  if (state_ != UavState::waiting) return std::nullopt;  // the same answer again
  return start(status);
}

std::optional<SpeedChoice> UavAgent::restart(const msg::RegistrationStatus& status) {
  if (is_terminal(state_)) return std::nullopt;
  agent_logger()->warn(
      "uav={} seg={}: the service accepted the registration again (it "
      "restarted); flying the mission again from segment 0",
      uav_id_, segments_done());
  return start(status);
}

bool UavAgent::resume(const msg::RegistrationStatus& status) {
  if (is_terminal(state_)) return false;
  if (const auto mismatch = echo_mismatch(status)) {
    fail(FailureKind::protocol, "a new service accepted the flight: " + *mismatch);
    return false;
  }
  agent_logger()->info(
      "uav={} seg={}: a new service accepted the registration; the flight goes on where it "
      "is (the service flies the commands already given again)",
      uav_id_, segments_done());
  return true;
}

std::optional<SpeedChoice> UavAgent::start(const msg::RegistrationStatus& status) {
  if (const auto mismatch = echo_mismatch(status)) {
    fail(FailureKind::protocol, *mismatch);
    return std::nullopt;
  }
  // A fresh policy and a fresh learner, exactly as run_mission starts.
  learner_.reset();
  policy_ = make_policy(profile_.policy, profile_.speeds_mps, profile_.scenario.learning, rd_seed_);
  learner_.emplace(*policy_, profile_.reward, profile_.policy.text, rd_seed_, segments_);
  started_ = std::chrono::steady_clock::now();
  state_ = UavState::registered;

  // The UAV enters segment 0 at v_min: Mission::feasible_arms() of a new mission.
  const std::vector<std::size_t> feasible =
      feasible_arms(profile_.speeds_mps, profile_.speeds_mps.front(),
                    profile_.scenario.uav.a_max_mps2, profile_.segment_length_m);
  if (feasible.empty()) {
    fail(FailureKind::protocol, "no speed of V is reachable in segment 0");
    return std::nullopt;
  }
  return choose(0, feasible);
}

std::optional<SpeedChoice> UavAgent::choose(std::uint32_t segment_index,
                                            const std::vector<std::size_t>& feasible) {
  const std::size_t arm = learner_->select(feasible);
  command_ = SpeedChoice{segment_index, arm, profile_.speeds_mps[arm]};
  return command_;
}

KpiOutcome UavAgent::protocol_error(const std::string& what) {
  fail(FailureKind::protocol, what);
  return KpiOutcome::failed;
}

KpiOutcome UavAgent::on_kpi(const msg::LinkKpi& kpi) {
  if (is_terminal(state_) || state_ == UavState::waiting || !command_) return KpiOutcome::ignored;
  const std::uint32_t k = kpi.segment_index();
  if (k < command_->segment_index) return KpiOutcome::ignored;  // a duplicate
  if (k > command_->segment_index) {
    return protocol_error("KPI of segment " + std::to_string(k) + " while segment " +
                          std::to_string(command_->segment_index) + " was commanded");
  }
  if (kpi.done() != (k + 1 == segments_)) {
    return protocol_error("KPI of segment " + std::to_string(k) +
                          " has done=" + (kpi.done() ? "true" : "false") + " in a mission of " +
                          std::to_string(segments_) + " segments");
  }

  // What the KPI does not carry comes from this flight: the command, and the mission's state
  // at the segment start as Mission keeps it.
  const std::vector<SegmentResult>& flown = learner_->run().segments;
  const dds::CommandedSegment commanded{
      command_->arm, command_->speed_mps,
      flown.empty() ? profile_.speeds_mps.front() : flown.back().speed_mps,
      learner_->next_start_time_s()};
  try {
    learner_->observe(dds::to_core_segment(kpi, commanded));
  } catch (const std::invalid_argument& e) {
    fail(FailureKind::internal, std::string("policy update: ") + e.what());
    return KpiOutcome::failed;
  }
  state_ = UavState::flying;

  if (kpi.done()) {
    ended_ = std::chrono::steady_clock::now();
    state_ = UavState::done;
    command_.reset();
    return KpiOutcome::done;
  }
  const std::vector<std::size_t> feasible =
      dds::arms_in_range(profile_.speeds_mps, kpi.next_v_lo_mps(), kpi.next_v_hi_mps());
  if (feasible.empty()) {
    return protocol_error("KPI of segment " + std::to_string(k) + ": no speed of V in [" +
                          std::to_string(kpi.next_v_lo_mps()) + ", " +
                          std::to_string(kpi.next_v_hi_mps()) + "] m/s");
  }
  choose(k + 1, feasible);
  return KpiOutcome::command;
}

bool UavAgent::fail(FailureKind kind, std::string reason, std::uint16_t reason_code) {
  if (is_terminal(state_)) return false;
  failure_ = Failure{kind, reason_code, std::move(reason)};
  state_ = UavState::failed;
  ended_ = std::chrono::steady_clock::now();
  command_.reset();
  if (kind == FailureKind::rejected) {
    agent_logger()->error("uav={}: registration rejected reason_code={} reason=\"{}\"", uav_id_,
                          reason_code, failure_.reason);
  } else if (kind != FailureKind::interrupted && kind != FailureKind::timed_out) {
    // (Timeouts and interruptions are logged by the fleet host, one line for many UAVs.)
    agent_logger()->error("uav={} seg={}: failed kind={} reason_code={} reason=\"{}\"", uav_id_,
                          segments_done(), to_string(kind), reason_code, failure_.reason);
  }
  return true;
}

double UavAgent::flight_wall_s() const {
  if (started_ == std::chrono::steady_clock::time_point{}) return 0.0;
  const auto end = is_terminal(state_) ? ended_ : std::chrono::steady_clock::now();
  return std::chrono::duration<double>(end - started_).count();
}

}  // namespace skylink::agent
