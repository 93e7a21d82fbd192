#include "skylink/mission/replay_sampler.hpp"

#include <stdexcept>

namespace skylink {

LinkState RecordingSampler::sample(std::size_t index, const Position3& p,
                                   std::int32_t previous_serving) {
  if (index != states_.size()) {
    throw std::logic_error("RecordingSampler: samples must be asked for in order");
  }
  states_.push_back(source_.sample(index, p, previous_serving));
  return states_.back();
}

LinkState ReplaySampler::sample(std::size_t index, const Position3& /*p*/,
                                std::int32_t /*previous_serving*/) {
  return states_.at(index);
}

LinkState ReplaySampler::sample_cell(const Position3& p, std::int32_t cell) {
  return live_ != nullptr ? live_->sample_cell(p, cell) : LinkSampler::sample_cell(p, cell);
}

}  // namespace skylink

#include "skylink/mission/mission_plan.hpp"

namespace skylink {

std::vector<LinkState> record_path_states(const MissionPlan& plan, LinkSampler& source,
                                          bool strongest_only) {
  // The same samples a flight evaluates: k * spacing for every k with k * spacing < length.
  const double length_m = plan.trajectory->length_m();
  std::vector<LinkState> states;
  std::int32_t previous = -1;
  for (std::size_t k = 0; static_cast<double>(k) * plan.sample_spacing_m < length_m - 1e-9; ++k) {
    const Point2 xy = plan.trajectory->position_at(static_cast<double>(k) * plan.sample_spacing_m);
    states.push_back(source.sample(k, {xy.x_m, xy.y_m, plan.altitude_m}, previous));
    if (!strongest_only) previous = states.back().serving;
  }
  return states;
}

}  // namespace skylink
