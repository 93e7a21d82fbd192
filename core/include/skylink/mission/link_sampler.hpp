// The link state at one sample of a path, and where it comes from. Missions ask a sampler
// for the state at each sample; the sampler is the exact model or the radio map cache.
#pragma once

#include <cstddef>
#include <cstdint>

#include "skylink/link/cell_powers.hpp"

namespace skylink {

struct LinkState {
  std::int32_t serving = -1;  // index into the network's cells; -1 before the first sample
  double sinr_dB = 0.0;       // mean SINR
  double rate_bps = 0.0;      // ergodic rate
  bool disconnected = false;  // rate below target
};

// Not thread-safe: each thread (or each worker) owns its sampler.
class LinkSampler {
 public:
  virtual ~LinkSampler() = default;

  // The state at sample `index` of the path (at position p), given the cell that served
  // the previous sample (-1: none). With a handover hysteresis of H dB the UAV keeps its
  // serving cell until another cell is stronger by more than H (A3-style); with 0 dB it
  // always takes the strongest cell. Samples are asked for in order, each once per flight.
  virtual LinkState sample(std::size_t index, const Position3& p,
                           std::int32_t previous_serving) = 0;

  // The state at p when `cell` serves, whichever cell is strongest: the a3 handover model
  // (docs/model.md Section 10) chooses the cell itself. A sampler that replays recorded
  // states cannot answer and throws std::logic_error.
  virtual LinkState sample_cell(const Position3& p, std::int32_t cell);
};

}  // namespace skylink
