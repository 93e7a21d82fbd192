// One UAV's agent: protocol steps 3 and 5 of docs/dds.md, on the service's samples but without
// a DDS entity (the fleet host reads and writes). On an accepted status it picks the speed of
// segment 0; each segment's KPI becomes a core SegmentResult (dds::to_core_segment, the one
// translation) that core's SegmentLearner observes before it picks the next speed. run_mission
// (`skylink fly`) drives the same learner, so a lock-step mission over DDS gives the same arms
// and rewards, bit for bit.
//
// Not thread-safe: the fleet host serialises the calls of one UAV.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "skylink/agent/agent_profile.hpp"
#include "skylink/bandit/policy.hpp"
#include "skylink/kpiPubSubTypes.h"
#include "skylink/mission/segment_learner.hpp"
#include "skylink/statusPubSubTypes.h"

namespace skylink::agent {

enum class UavState : std::uint8_t {
  waiting,     // registration written, no status yet
  registered,  // accepted; segment 0 commanded (or about to be), no KPI yet
  flying,      // at least one KPI received
  done,        // the KPI with done = true arrived
  failed,      // see Failure
};
const char* to_string(UavState state);
inline bool is_terminal(UavState s) {
  return s == UavState::done || s == UavState::failed;
}

enum class FailureKind : std::uint8_t {
  none,
  rejected,     // the service refused the registration (reason_code, reason)
  expired,      // REASON_EXPIRED, or the service disposed the UAV's instance mid-mission
  timed_out,    // nothing from the service for --timeout-s
  protocol,     // the service broke the protocol (bad echo, segment out of order, no arms)
  interrupted,  // SIGINT/SIGTERM before the mission ended
  internal,     // the agent could not go on (a DDS write failed, a non-finite reward)
};
const char* to_string(FailureKind kind);

struct Failure {
  FailureKind kind = FailureKind::none;
  std::uint16_t reason_code = 0;  // the service's code when it gave one
  std::string reason;
};

enum class KpiOutcome : std::uint8_t {
  command,  // the next segment's speed is in next_command()
  done,     // the mission is complete
  ignored,  // a duplicate or a KPI for another flight; nothing changed
  failed,   // the KPI broke the protocol; see failure()
};

// The command an agent sends: the speed of segment `segment_index`, arm `arm` of V.
struct SpeedChoice {
  std::uint32_t segment_index = 0;
  std::size_t arm = 0;
  double speed_mps = 0.0;  // exactly V[arm]
};

class UavAgent {
 public:
  UavAgent(std::uint32_t uav_id, std::uint64_t rd_seed, const AgentProfile& profile);

  std::uint32_t uav_id() const { return uav_id_; }
  std::uint64_t rd_seed() const { return rd_seed_; }
  UavState state() const { return state_; }
  const Failure& failure() const { return failure_; }

  // The service's status. Accepted while waiting: checks the echo, makes a fresh policy and
  // returns the command of segment 0 (protocol step 3). Rejected: the UAV fails. Ignored
  // (nullopt) once the UAV is done or failed.
  std::optional<SpeedChoice> on_status(const msg::RegistrationStatus& status);

  // Starts the mission again from segment 0 with a fresh policy and no records: the service
  // lost the UAV (it restarted) and accepted its registration again. Returns segment 0's command.
  std::optional<SpeedChoice> restart(const msg::RegistrationStatus& status);
  // Goes on where the flight is: a new service accepted the registration and flies the
  // commands already given again (they are in the speed_command writer's history), so the
  // KPI of the commanded segment will come. False (and failed) if the new service's echo
  // differs from the registration.
  bool resume(const msg::RegistrationStatus& status);

  // The KPI of the commanded segment (protocol step 5).
  KpiOutcome on_kpi(const msg::LinkKpi& kpi);
  // The last command chosen (valid after on_status accepted or KpiOutcome::command).
  const std::optional<SpeedChoice>& next_command() const { return command_; }

  // Ends the UAV as failed unless it is already done or failed; false if it was.
  bool fail(FailureKind kind, std::string reason, std::uint16_t reason_code = 0);

  // The mission so far in core's terms (the learner's run): segments, rewards and nbar_H, and
  // the summary summed like Mission::summary(). policy is the --policy text, seed the rd_seed.
  const MissionRun& run() const { return learner_ ? learner_->run() : empty_run_; }
  std::size_t segments_done() const { return run().segments.size(); }
  std::size_t segments_planned() const { return segments_; }
  // Wall time from the accepted status to the last KPI (or to now while flying).
  double flight_wall_s() const;

 private:
  std::optional<SpeedChoice> start(const msg::RegistrationStatus& status);
  std::optional<std::string> echo_mismatch(const msg::RegistrationStatus& status) const;
  std::optional<SpeedChoice> choose(std::uint32_t segment_index,
                                    const std::vector<std::size_t>& feasible);
  KpiOutcome protocol_error(const std::string& what);

  std::uint32_t uav_id_;
  std::uint64_t rd_seed_;
  const AgentProfile& profile_;
  std::size_t segments_;
  UavState state_ = UavState::waiting;
  Failure failure_;
  std::unique_ptr<SpeedPolicy> policy_;
  std::optional<SegmentLearner> learner_;  // of the current flight; made on acceptance
  MissionRun empty_run_;                   // run() before the first acceptance
  std::optional<SpeedChoice> command_;
  std::chrono::steady_clock::time_point started_{};
  std::chrono::steady_clock::time_point ended_{};
};

}  // namespace skylink::agent
