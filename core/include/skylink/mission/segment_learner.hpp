// The learning half of the paper's Algorithm 1 for one UAV, one segment at a time:
//   select(feasible)  the arm of the next segment among the reachable speeds V~ (line 3-4),
//   observe(segment)  nbar_H (line 6), the reward r_v(t) of Eq. (reward), the policy update,
// and the mission so far (segments, rewards, nbar_H and the summary). run_mission drives it with
// a core Mission; skylink-agent drives it with the KPIs it reads over DDS. The two share this
// one code path, so a UAV learning over DDS picks the arms `skylink fly` picks, bit for bit.
//
// Not thread-safe: one caller at a time per learner.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "skylink/bandit/policy.hpp"
#include "skylink/mission/mission_run.hpp"
#include "skylink/mission/reward.hpp"

namespace skylink {

class SegmentLearner {
 public:
  // `policy` must outlive the learner. `policy_label` and `seed` only label run().
  SegmentLearner(SpeedPolicy& policy, RewardFunction reward, std::string policy_label,
                 std::uint64_t seed, std::size_t segments_planned = 0);

  // The arm of the next segment, chosen by the policy among `feasible` (non-empty, strictly
  // ascending; the policy throws std::invalid_argument otherwise).
  std::size_t select(const std::vector<std::size_t>& feasible);

  // The flown segment of the arm select() returned: its reward goes back to the policy, and the
  // segment joins the run. Returns r_v(t). Throws std::logic_error without a selected arm,
  // std::invalid_argument when segment.arm is not that arm or the reward is not finite; nothing
  // changes then.
  double observe(SegmentResult segment);

  // Whether an arm was selected and its segment not yet observed.
  bool awaiting_segment() const { return pending_arm_.has_value(); }
  // Mission time at the start of the next segment: the durations observed, summed in order.
  double next_start_time_s() const { return travel_time_s_; }

  // The mission so far; run().summary sums the observed segments in the order Mission does.
  const MissionRun& run() const { return run_; }
  MissionSummary summary() const;
  // Moves the run out, with its summary; the learner is spent afterwards.
  MissionRun take_run();

 private:
  SpeedPolicy& policy_;
  RewardFunction reward_;
  HandoverAverage handovers_;
  std::optional<std::size_t> pending_arm_;
  MissionRun run_;
  // Running totals in segment order, as Mission keeps them (bit-identical sums).
  double travel_time_s_ = 0.0;
  double distance_m_ = 0.0;
  double energy_J_ = 0.0;
  HandoverEventTotals events_;
  double disconnected_s_ = 0.0;
};

}  // namespace skylink
