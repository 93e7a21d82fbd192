#include "skylink/agent/uav_agent.hpp"

#include <cmath>
#include <stdexcept>

#include "skylink/agent/agent_logger.hpp"
#include "skylink/mobility/speed_profile.hpp"

namespace skylink::agent {
namespace {

// Slack of the KPI's feasible range against the speed set (protocol step 5).
constexpr double kSpeedSlack_mps = 1e-9;

// Mission::summary() over the segments flown, summed in the same order (mission.cpp).
MissionSummary summarise(const std::vector<SegmentResult>& segments) {
  MissionSummary s;
  s.segments = segments.size();
  for (const SegmentResult& r : segments) {
    s.travel_time_s += r.duration_s;
    s.distance_m += r.distance_m;
    s.energy_J += r.energy_J;
    s.disconnected_s += r.disconnected_s;
  }
  s.handovers = segments.empty() ? 0 : segments.back().ho_total;
  if (s.travel_time_s > 0.0) {
    s.mean_power_W = s.energy_J / s.travel_time_s;
    s.ho_rate_per_s = s.handovers / s.travel_time_s;
    s.mean_speed_mps = s.distance_m / s.travel_time_s;
  }
  if (s.distance_m > 0.0) s.ho_rate_per_km = s.handovers / (s.distance_m / 1000.0);
  return s;
}

}  // namespace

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
  run_.policy = profile_.policy.text;
  run_.seed = rd_seed_;
}

std::optional<std::string> UavAgent::echo_mismatch(const ServiceStatus& status) const {
  const UavConfig& uav = profile_.scenario.uav;
  if (status.segments != segments_ || status.v_min_mps != uav.v_min_mps ||
      status.v_max_mps != uav.v_max_mps || status.v_step_mps != uav.v_step_mps) {
    return "status echo segments=" + std::to_string(status.segments) +
           " v=" + std::to_string(status.v_min_mps) + ".." + std::to_string(status.v_max_mps) +
           " step " + std::to_string(status.v_step_mps) + " differs from the registration (" +
           std::to_string(segments_) + ", " + std::to_string(uav.v_min_mps) + ".." +
           std::to_string(uav.v_max_mps) + " step " + std::to_string(uav.v_step_mps) + ")";
  }
  return std::nullopt;
}

std::optional<SpeedChoice> UavAgent::on_status(const ServiceStatus& status) {
  if (is_terminal(state_)) return std::nullopt;
  if (!status.accepted) {
    // The status topic is keyed by uav_id, so the service's answer to someone else's
    // registration for this uav_id (wrong writer, conflicting mission) lands on this
    // instance too. Once accepted, only an answer about this UAV's own flight (expired,
    // internal error) ends it; anything else would let another participant stop our UAV.
    const bool about_our_flight =
        status.reason_code == kReasonExpired || status.reason_code == kReasonInternalError;
    if (state_ != UavState::waiting && !about_our_flight) {
      agent_logger()->warn("uav={}: ignoring a rejection (code={} {}) of another registration "
                           "for this uav_id; this UAV keeps flying",
                           uav_id_, status.reason_code, status.reason);
      return std::nullopt;
    }
    const FailureKind kind =
        status.reason_code == kReasonExpired ? FailureKind::expired : FailureKind::rejected;
    fail(kind, status.reason, status.reason_code);
    return std::nullopt;
  }
  if (state_ != UavState::waiting) return std::nullopt;  // the same answer again
  return start(status);
}

std::optional<SpeedChoice> UavAgent::restart(const ServiceStatus& status) {
  if (is_terminal(state_)) return std::nullopt;
  agent_logger()->warn(
      "uav={} seg={}: the service accepted the registration again (it "
      "restarted); flying the mission again from segment 0",
      uav_id_, run_.segments.size());
  return start(status);
}

std::optional<SpeedChoice> UavAgent::start(const ServiceStatus& status) {
  if (const auto mismatch = echo_mismatch(status)) {
    fail(FailureKind::protocol, *mismatch);
    return std::nullopt;
  }
  // A fresh learner and fresh records, exactly as run_mission starts.
  policy_ = make_policy(profile_.policy, profile_.speeds_mps, profile_.scenario.learning, rd_seed_);
  handovers_ = HandoverAverage{};
  run_.segments.clear();
  run_.rewards.clear();
  run_.mean_handovers.clear();
  run_.segments.reserve(segments_);
  run_.summary = MissionSummary{};
  time_s_ = 0.0;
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
  const std::size_t arm = policy_->select(feasible);
  command_ = SpeedChoice{0, arm, profile_.speeds_mps[arm]};
  return command_;
}

SegmentResult UavAgent::to_segment(const SegmentKpi& kpi) const {
  SegmentResult r;
  r.index = kpi.segment_index;
  r.arm = command_->arm;
  r.entry_speed_mps =
      run_.segments.empty() ? profile_.speeds_mps.front() : run_.segments.back().speed_mps;
  r.speed_mps = command_->speed_mps;
  r.start_time_s = time_s_;
  r.duration_s = kpi.duration_s;
  r.distance_m = kpi.distance_m;
  r.energy_J = kpi.energy_J;
  r.mean_power_W = kpi.mean_power_W;
  // The KPI carries rho_D, not T_D: rebuilt as rho_D * duration (may differ from the service's
  // own sum in the last bit; the reward uses rho_D itself).
  r.disconnected_s = kpi.rho_d * kpi.duration_s;
  r.rho_d = kpi.rho_d;
  r.ho_count = kpi.ho_count_segment;
  r.ho_total = kpi.ho_count_total;
  r.mean_sinr_dB = kpi.mean_sinr_dB;
  r.mean_rate_bps = kpi.mean_rate_bps;
  r.serving_cells = {kpi.serving_cell};  // the KPI names only the cell at the segment end
  r.end_position = {kpi.x_m, kpi.y_m};
  r.done = kpi.done;
  return r;
}

KpiOutcome UavAgent::protocol_error(const std::string& what) {
  fail(FailureKind::protocol, what);
  return KpiOutcome::failed;
}

KpiOutcome UavAgent::on_kpi(const SegmentKpi& kpi) {
  if (is_terminal(state_) || state_ == UavState::waiting || !command_) return KpiOutcome::ignored;
  if (kpi.segment_index < command_->segment_index) return KpiOutcome::ignored;  // a duplicate
  if (kpi.segment_index > command_->segment_index) {
    return protocol_error("KPI of segment " + std::to_string(kpi.segment_index) +
                          " while segment " + std::to_string(command_->segment_index) +
                          " was commanded");
  }
  const std::size_t k = kpi.segment_index;
  if (kpi.done != (k + 1 == segments_)) {
    return protocol_error("KPI of segment " + std::to_string(k) +
                          " has done=" + (kpi.done ? "true" : "false") + " in a mission of " +
                          std::to_string(segments_) + " segments");
  }

  // core's run_mission, after fly_segment: nbar_H (Algorithm 1 line 6), reward (Eq. reward),
  // policy update; then the next select among the feasible arms.
  SegmentResult segment = to_segment(kpi);
  const double nbar = handovers_.add(segment.ho_count);
  const double r = profile_.reward.reward(segment, nbar);
  try {
    policy_->update(command_->arm, r);
  } catch (const std::invalid_argument& e) {
    fail(FailureKind::internal, std::string("policy update: ") + e.what());
    return KpiOutcome::failed;
  }
  time_s_ += segment.duration_s;
  run_.rewards.push_back(r);
  run_.mean_handovers.push_back(nbar);
  run_.segments.push_back(std::move(segment));
  state_ = UavState::flying;

  if (kpi.done) {
    run_.summary = summarise(run_.segments);
    ended_ = std::chrono::steady_clock::now();
    state_ = UavState::done;
    command_.reset();
    return KpiOutcome::done;
  }
  std::vector<std::size_t> feasible;
  for (std::size_t a = 0; a < profile_.speeds_mps.size(); ++a) {
    const double v = profile_.speeds_mps[a];
    if (v >= kpi.next_v_lo_mps - kSpeedSlack_mps && v <= kpi.next_v_hi_mps + kSpeedSlack_mps) {
      feasible.push_back(a);
    }
  }
  if (feasible.empty()) {
    return protocol_error("KPI of segment " + std::to_string(k) + ": no speed of V in [" +
                          std::to_string(kpi.next_v_lo_mps) + ", " +
                          std::to_string(kpi.next_v_hi_mps) + "] m/s");
  }
  const std::size_t arm = policy_->select(feasible);
  command_ = SpeedChoice{static_cast<std::uint32_t>(k + 1), arm, profile_.speeds_mps[arm]};
  return KpiOutcome::command;
}

bool UavAgent::fail(FailureKind kind, std::string reason, std::uint16_t reason_code) {
  if (is_terminal(state_)) return false;
  failure_ = Failure{kind, reason_code, std::move(reason)};
  state_ = UavState::failed;
  run_.summary = summarise(run_.segments);
  ended_ = std::chrono::steady_clock::now();
  command_.reset();
  if (kind == FailureKind::rejected) {
    agent_logger()->error("uav={}: registration rejected reason_code={} reason=\"{}\"", uav_id_,
                          reason_code, failure_.reason);
  } else if (kind != FailureKind::interrupted && kind != FailureKind::timed_out) {
    // (Timeouts and interruptions are logged by the fleet host, one line for many UAVs.)
    agent_logger()->error("uav={} seg={}: failed kind={} reason_code={} reason=\"{}\"", uav_id_,
                          run_.segments.size(), to_string(kind), reason_code, failure_.reason);
  }
  return true;
}

double UavAgent::flight_wall_s() const {
  if (started_ == std::chrono::steady_clock::time_point{}) return 0.0;
  const auto end = is_terminal(state_) ? ended_ : std::chrono::steady_clock::now();
  return std::chrono::duration<double>(end - started_).count();
}

}  // namespace skylink::agent
