// Flies a whole mission with one policy: the loop of the paper's Algorithm 1, a core Mission
// flying each segment that a SegmentLearner chose.
#pragma once

#include "skylink/bandit/policy.hpp"
#include "skylink/mission/mission.hpp"
#include "skylink/mission/mission_run.hpp"
#include "skylink/mission/reward.hpp"

namespace skylink {

// Each segment: the learner picks among the feasible arms, the mission flies it, the learner
// observes it (reward of Eq. (reward) back to the policy).
MissionRun run_mission(Mission& mission, SpeedPolicy& policy, const RewardFunction& reward,
                       LinkSampler& sampler, bool record_samples = false);

}  // namespace skylink
