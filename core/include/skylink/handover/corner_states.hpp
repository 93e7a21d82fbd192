// The data link of a cell that serves without being the strongest, for the a3 model
// (docs/model.md Section 10.1): the UAV keeps its cell through the A3 offset and the
// time-to-trigger past a border, on about a quarter of its path. Evaluating that cell's
// mean SINR and ergodic rate exactly (LinkModel::metrics) was a third of an a3 mission.
//
// The table holds, at every corner of the neighbour table's tiles, the exact state of the
// kCornerCells strongest cells; inside a tile whose four corners all hold the serving cell,
// its SINR (dB) and rate are interpolated bilinearly. As in the radio map, a tile whose
// corners disagree on the cell's connectivity or lie within kHoleBand_rel of the target rate
// (a coverage-hole edge) is resolved on a finer sub-grid of exact states, kSubdivisions per
// side, built with the table; a sub-square still in the band is left to the caller's exact
// path, so the interpolation never moves a hole's edge. bench/a3_shortcut_error measures the
// error, bench/a3_statistics the handover statistics (docs/performance.md).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "skylink/link/link_model.hpp"
#include "skylink/mission/link_sampler.hpp"
#include "skylink/radiomap/border_table.hpp"
#include "skylink/radiomap/grid.hpp"

namespace skylink {

class CornerStates {
 public:
  // The strongest cells kept per corner: the cells a measurement ranks (the serving cell and
  // the 8 strongest others); a serving cell weaker than those is left to the exact path.
  static constexpr std::size_t kCornerCells = 9;
  // Sub-squares per tile side at hole edges: 5 m for the 25 m tiles, the radio map's step.
  static constexpr std::size_t kSubdivisions = 5;
  // The hole band on the sub-grid's 5 m squares: bench/a3_shortcut_error finds no
  // connectivity flip there even without a band; 1 % keeps a margin.
  static constexpr double kSubBand_rel = 0.01;

  // spec: the neighbour table's corner grid. Independent of the thread count.
  CornerStates(const LinkModel& model, const GridSpec& spec, unsigned threads);

  // The state of `cell` at p interpolated from the tile's corners (or its sub-grid at a hole
  // edge); false where a corner does not hold the cell, or where the sub-square's corners
  // are not clear of the target rate on one side by sub_band_rel (bench/a3_shortcut_error
  // measures the default against others).
  bool state(const Position3& p, std::int32_t cell, LinkState& out,
             double sub_band_rel = kSubBand_rel) const;

  // Tile-cell pairs with a sub-grid.
  std::size_t refined_pairs() const { return refined_.size(); }
  std::size_t memory_bytes() const {
    return states_.size() * sizeof(State) + refined_begin_.size() * sizeof(std::uint32_t) +
           refined_.size() * sizeof(Refined) + sub_states_.size() * sizeof(SubState);
  }

 private:
  struct State {
    std::int32_t cell = -1;
    float sinr_dB = 0.0f;
    float rate_bps = 0.0f;
  };
  struct SubState {
    float sinr_dB = 0.0f;
    float rate_bps = 0.0f;
  };
  struct Refined {
    std::int32_t cell = -1;
    std::uint32_t first = 0;  // into sub_states_: (kSubdivisions + 1)^2 points, row-major
  };

  // The corner points of tile (i, j): (i, j), (i + 1, j), (i, j + 1), (i + 1, j + 1).
  std::array<std::size_t, 4> corner_points(std::size_t i, std::size_t j) const;
  const State* find(std::size_t point, std::int32_t cell) const;
  // Whether corner rates (r[0..3]) are clear of the band and on one side of the target.
  bool clear_of_target(const double (&rate_bps)[4], double hole_band_rel) const;
  void refine_hole_edges(const LinkModel& model, unsigned threads);

  GridSpec spec_;
  std::size_t nx_, ny_;
  double target_rate_bps_;
  std::vector<State> states_;  // kCornerCells per corner point, row-major
  // Per tile, CSR into refined_: the cells whose corners straddle or touch the hole band.
  std::vector<std::uint32_t> refined_begin_;
  std::vector<Refined> refined_;
  std::vector<SubState> sub_states_;
};

}  // namespace skylink
