// Records a path's link states once and replays them. A path's samples sit at fixed arc
// lengths whatever the speed, so their link states (serving cell, SINR, rate) do not depend
// on the policy: every policy and parameter flown on the same trajectory can share them.
// This is exact, not an approximation, and it is what makes common random numbers cheap.
#pragma once

#include <vector>

#include "skylink/mission/link_sampler.hpp"

namespace skylink {

class RecordingSampler final : public LinkSampler {
 public:
  explicit RecordingSampler(LinkSampler& source) : source_(source) {}

  LinkState sample(std::size_t index, const Position3& p, std::int32_t previous_serving) override;

  const std::vector<LinkState>& states() const { return states_; }
  std::vector<LinkState> take_states() { return std::move(states_); }

 private:
  LinkSampler& source_;
  std::vector<LinkState> states_;
};

class ReplaySampler final : public LinkSampler {
 public:
  // live, when given, answers sample_cell(): the a3 model asks for cells that are not the
  // recorded (strongest) ones, which depend on the flight, not only on the path.
  explicit ReplaySampler(const std::vector<LinkState>& states, LinkSampler* live = nullptr)
      : states_(states), live_(live) {}

  // Throws std::out_of_range past the recorded path.
  LinkState sample(std::size_t index, const Position3& p, std::int32_t previous_serving) override;
  LinkState sample_cell(const Position3& p, std::int32_t cell) override;

 private:
  const std::vector<LinkState>& states_;
  LinkSampler* live_;
};

}  // namespace skylink

namespace skylink {

struct MissionPlan;

// The link state of every sample of a plan's path, in order, from `source`: each sample
// given the previous sample's cell (the ideal model's association, hysteresis included), or
// with strongest_only the strongest cell at every sample (what the a3 model reads).
std::vector<LinkState> record_path_states(const MissionPlan& plan, LinkSampler& source,
                                          bool strongest_only = false);

}  // namespace skylink
