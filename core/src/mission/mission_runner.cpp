#include "skylink/mission/mission_runner.hpp"

#include "skylink/mission/segment_learner.hpp"

namespace skylink {

MissionRun run_mission(Mission& mission, SpeedPolicy& policy, const RewardFunction& reward,
                       LinkSampler& sampler, bool record_samples) {
  SegmentLearner learner(policy, reward, policy.name(), mission.plan().seed,
                         mission.plan().segments);
  std::vector<SampleRecord> samples;
  SampleSink sink;
  if (record_samples) sink = [&samples](const SampleRecord& s) { samples.push_back(s); };
  while (!mission.done()) {
    const std::size_t arm = learner.select(mission.feasible_arms());
    learner.observe(mission.fly_segment(arm, sampler, sink));
  }
  MissionRun run = learner.take_run();
  run.samples = std::move(samples);
  return run;
}

}  // namespace skylink
