#include "skylink/mission/exact_sampler.hpp"

#include <stdexcept>

#include "skylink/common/units.hpp"

namespace skylink {

std::size_t select_serving(const CellPowers& powers, std::size_t strongest,
                           std::int32_t previous_serving, double hysteresis_linear) {
  if (previous_serving < 0 || static_cast<std::size_t>(previous_serving) == strongest) {
    return strongest;
  }
  const double best_mW = powers.mean_mW[static_cast<Eigen::Index>(strongest)];
  const double kept_mW = powers.mean_mW[previous_serving];
  return best_mW > kept_mW * hysteresis_linear ? strongest
                                               : static_cast<std::size_t>(previous_serving);
}

LinkState LinkSampler::sample_cell(const Position3& /*p*/, std::int32_t /*cell*/) {
  throw std::logic_error("this link sampler cannot evaluate a chosen serving cell");
}

ExactSampler::ExactSampler(const LinkModel& model, double hysteresis_dB)
    : model_(model), hysteresis_linear_(db_to_linear(hysteresis_dB)), ws_(model.make_workspace()) {}

LinkState ExactSampler::sample(std::size_t /*index*/, const Position3& p,
                               std::int32_t previous_serving) {
  model_.compute_powers(p, ws_);
  const std::size_t serving = select_serving(ws_.powers, model_.strongest(ws_.powers),
                                             previous_serving, hysteresis_linear_);
  const LinkMetrics m = model_.metrics(ws_, serving);
  return {static_cast<std::int32_t>(serving), m.sinr_dB, m.rate_bps, m.disconnected};
}

LinkState ExactSampler::sample_cell(const Position3& p, std::int32_t cell) {
  model_.compute_powers(p, ws_);
  const LinkMetrics m = model_.metrics(ws_, static_cast<std::size_t>(cell));
  return {cell, m.sinr_dB, m.rate_bps, m.disconnected};
}

}  // namespace skylink
