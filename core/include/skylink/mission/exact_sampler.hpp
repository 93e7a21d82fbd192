// Link samples from the exact model: every sample evaluates every cell.
#pragma once

#include "skylink/link/link_model.hpp"
#include "skylink/mission/link_sampler.hpp"

namespace skylink {

class ExactSampler final : public LinkSampler {
 public:
  ExactSampler(const LinkModel& model, double hysteresis_dB);

  LinkState sample(std::size_t index, const Position3& p, std::int32_t previous_serving) override;
  LinkState sample_cell(const Position3& p, std::int32_t cell) override;

 private:
  const LinkModel& model_;
  double hysteresis_linear_;
  LinkWorkspace ws_;
};

// The serving cell after a measurement: the strongest, unless the previous one is within
// the hysteresis (strongest <= previous * hysteresis_linear keeps the previous).
std::size_t select_serving(const CellPowers& powers, std::size_t strongest,
                           std::int32_t previous_serving, double hysteresis_linear);

}  // namespace skylink
