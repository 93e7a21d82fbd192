// Flies a whole mission with one policy: the loop of the paper's Algorithm 1.
#pragma once

#include <string>
#include <vector>

#include "skylink/bandit/policy.hpp"
#include "skylink/mission/mission.hpp"
#include "skylink/mission/reward.hpp"

namespace skylink {

struct MissionRun {
  std::string policy;
  std::uint64_t seed = 0;
  std::vector<SegmentResult> segments;
  std::vector<double> rewards;        // r_v(t) of each segment
  std::vector<double> mean_handovers;  // nbar_H(t) of each segment
  std::vector<SampleRecord> samples;  // only when asked for
  MissionSummary summary;
};

// Each segment: the policy picks among the feasible arms, the mission flies it, the reward
// of Eq. (reward) goes back to the policy.
MissionRun run_mission(Mission& mission, SpeedPolicy& policy, const RewardFunction& reward,
                       LinkSampler& sampler, bool record_samples = false);

}  // namespace skylink
