#include "skylink/mission/segment_learner.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace skylink {

SegmentLearner::SegmentLearner(SpeedPolicy& policy, RewardFunction reward,
                               std::string policy_label, std::uint64_t seed,
                               std::size_t segments_planned)
    : policy_(policy), reward_(std::move(reward)) {
  run_.policy = std::move(policy_label);
  run_.seed = seed;
  run_.segments.reserve(segments_planned);
  run_.rewards.reserve(segments_planned);
  run_.mean_handovers.reserve(segments_planned);
}

std::size_t SegmentLearner::select(const std::vector<std::size_t>& feasible) {
  const std::size_t arm = policy_.select(feasible);
  pending_arm_ = arm;
  return arm;
}

double SegmentLearner::observe(SegmentResult segment) {
  if (!pending_arm_) throw std::logic_error("SegmentLearner::observe: no arm was selected");
  if (segment.arm != *pending_arm_) {
    throw std::invalid_argument("SegmentLearner::observe: segment flown at arm " +
                                std::to_string(segment.arm) + ", selected arm " +
                                std::to_string(*pending_arm_));
  }
  // nbar_H(t) (Algorithm 1, line 6) on a copy: nothing changes if the update throws.
  HandoverAverage handovers = handovers_;
  const double nbar = handovers.add(segment.ho_count);
  const double r = reward_.reward(segment, nbar);  // Eq. (reward)
  policy_.update(*pending_arm_, r);                // throws for a non-finite reward
  handovers_ = handovers;
  pending_arm_.reset();
  travel_time_s_ += segment.duration_s;
  distance_m_ += segment.distance_m;
  energy_J_ += segment.energy_J;
  disconnected_s_ += segment.disconnected_s;
  events_.add(segment);
  run_.rewards.push_back(r);
  run_.mean_handovers.push_back(nbar);
  run_.segments.push_back(std::move(segment));
  run_.summary = summary();
  return r;
}

MissionSummary SegmentLearner::summary() const {
  // Mission counts handovers along the way; the last segment's running total is that count.
  const std::uint32_t handovers = run_.segments.empty() ? 0 : run_.segments.back().ho_total;
  return make_summary(run_.segments.size(), distance_m_, travel_time_s_, energy_J_,
                      disconnected_s_, handovers, events_);
}

MissionRun SegmentLearner::take_run() {
  run_.summary = summary();
  return std::move(run_);
}

}  // namespace skylink
