#include "skylink/mission/mission_runner.hpp"

namespace skylink {

MissionRun run_mission(Mission& mission, SpeedPolicy& policy, const RewardFunction& reward,
                       LinkSampler& sampler, bool record_samples) {
  MissionRun run;
  run.policy = policy.name();
  run.seed = mission.plan().seed;
  run.segments.reserve(mission.plan().segments);
  SampleSink sink;
  if (record_samples) sink = [&run](const SampleRecord& s) { run.samples.push_back(s); };
  HandoverAverage handovers;
  while (!mission.done()) {
    const std::vector<std::size_t> feasible = mission.feasible_arms();
    const std::size_t arm = policy.select(feasible);
    SegmentResult segment = mission.fly_segment(arm, sampler, sink);
    const double nbar = handovers.add(segment.ho_count);
    const double r = reward.reward(segment, nbar);
    policy.update(arm, r);
    run.rewards.push_back(r);
    run.mean_handovers.push_back(nbar);
    run.segments.push_back(std::move(segment));
  }
  run.summary = mission.summary();
  return run;
}

}  // namespace skylink
