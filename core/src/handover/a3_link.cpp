#include "skylink/handover/a3_link.hpp"

namespace skylink {

A3Link::A3Link(std::shared_ptr<const MeasurementContext> context, std::uint64_t seed)
    : l1_period_s_(context->config.l1_period_s),
      corner_states_(context->corner_states),
      measurement_(context, seed),
      procedure_(context->config) {}

LinkState A3Link::step(double t_s, double path_m, double speed_mps, std::size_t sample,
                       const Position3& sample_p, LinkSampler& sampler) {
  if (sample != sample_) {
    // The strongest cell's state: the ideal model's association, and the interference level
    // the measurements need.
    strongest_ = sampler.sample(sample, sample_p, -1);
    sample_ = sample;
    data_.serving = -1;
  }
  measurement_.measure(sample, sample_p, path_m, speed_mps, strongest_, procedure_.serving(),
                       cells_);
  procedure_.step(t_s, cells_);
  const std::int32_t serving = procedure_.serving();
  if (serving < 0) return {-1, strongest_.sinr_dB, 0.0, true};
  if (data_.serving != serving) {
    if (serving == strongest_.serving) {
      data_ = strongest_;
    } else if (!corner_states_ || !corner_states_->state(sample_p, serving, data_)) {
      data_ = sampler.sample_cell(sample_p, serving);
    }
  }
  return data_;
}

}  // namespace skylink
