// One UAV's radio link under the a3 model (docs/model.md Section 10): at every L1 instant
// it measures (measurement_model.hpp), runs the handover procedure
// (handover_procedure.hpp) and reads the data link of the cell the procedure serves from.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "skylink/handover/handover_procedure.hpp"
#include "skylink/handover/measurement_model.hpp"
#include "skylink/mission/link_sampler.hpp"

namespace skylink {

class A3Link {
 public:
  A3Link(std::shared_ptr<const MeasurementContext> context, std::uint64_t seed);

  double l1_period_s() const { return l1_period_s_; }

  // The instant t_s, path_m into the path at speed_mps. Mean powers and the data link are
  // those of the path sample the UAV is in (index `sample`, at sample_p), as in the ideal
  // model; the data link is that of the cell the procedure serves from, evaluated again only
  // when the sample or the cell changes. Fading and the procedure run at every instant. Returns the
  // data link that holds until the next instant: the serving cell's state, or while re-establishing
  // the strongest cell's SINR with rate 0, disconnected, and serving -1.
  LinkState step(double t_s, double path_m, double speed_mps, std::size_t sample,
                 const Position3& sample_p, LinkSampler& sampler);

  const HandoverProcedure& procedure() const { return procedure_; }

 private:
  double l1_period_s_;
  std::shared_ptr<const CornerStates> corner_states_;
  MeasurementModel measurement_;
  HandoverProcedure procedure_;
  std::vector<CellMeasurement> cells_;
  // The current path sample's states: the strongest cell's, and the serving cell's.
  std::size_t sample_ = static_cast<std::size_t>(-1);
  LinkState strongest_;
  LinkState data_;
};

}  // namespace skylink
