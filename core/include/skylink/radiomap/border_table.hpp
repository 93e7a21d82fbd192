// The radio map's answer at cell borders and coverage-hole edges. A grid square whose four
// corners differ in serving cell or in connectivity cannot be interpolated as one cell's
// link: instead, when the map is built, every cell that could serve inside the square (the
// two strongest at each corner) is evaluated exactly at the four corners as if it served.
// A sample then computes the candidates' mean received powers (a few cells, not the whole
// network), takes the strongest (paper Section II-B: association to the strongest mean
// power), and interpolates that cell's SINR and rate from the table. docs/performance.md measures
// the result against the exact model.
#pragma once

#include <cstdint>
#include <vector>

#include "skylink/link/link_model.hpp"
#include "skylink/radiomap/grid.hpp"

namespace skylink {

// At most two candidates per corner.
inline constexpr std::size_t kMaxBorderCandidates = 8;

// Near a coverage-hole edge (a candidate's corner rates within kHoleBand_rel of the target
// rate), a candidate's rate is also kept on a sub-grid of kSubdivisions x kSubdivisions
// squares (1 m at the default 5 m step), where interpolation places the edge far more
// closely than over the whole square.
inline constexpr std::size_t kSubdivisions = 4;
inline constexpr std::size_t kFinePoints = (kSubdivisions + 1) * (kSubdivisions + 1);
inline constexpr double kHoleBand_rel = 0.05;
inline constexpr std::uint32_t kNoFineGrid = 0xffffffffu;

// One candidate serving cell of a border square, at its corners in the order
// (i, j), (i + 1, j), (i, j + 1), (i + 1, j + 1).
struct BorderCandidate {
  std::int32_t cell = 0;  // index into LinkModel::cells()
  // First of this candidate's kFinePoints sub-grid rates in BorderTable::fine_rate_bps
  // (row-major from corner (i, j)), or kNoFineGrid away from hole edges.
  std::uint32_t fine = kNoFineGrid;
  float sinr_dB[4] = {};    // mean SINR if this cell serves
  double rate_bps[4] = {};  // exact ergodic rate if this cell serves
};

// The candidates of every border square, square (i, j) = j * (nx - 1) + i, as a compressed
// table: square s owns candidates[begin[s] .. begin[s + 1]), sorted by cell index. A square
// that is not on a border owns none. An empty table (no begin) means no square is refined.
struct BorderTable {
  std::vector<std::uint32_t> begin;
  std::vector<BorderCandidate> candidates;
  std::vector<float> fine_rate_bps;

  bool empty() const { return begin.empty(); }
  std::size_t squares() const { return begin.empty() ? 0 : begin.size() - 1; }
  std::size_t memory_bytes() const {
    return begin.size() * sizeof(std::uint32_t) + candidates.size() * sizeof(BorderCandidate) +
           fine_rate_bps.size() * sizeof(float);
  }
};

// Whether square (i, j) of the grid needs the table: its corners differ in serving cell or
// in being connected.
bool is_border_square(const Grid& grid, std::size_t i, std::size_t j);

// Evaluates the candidates of every border square with the exact model on `threads` threads.
// Every square is computed on its own, so the table does not depend on the thread count.
BorderTable build_border_table(const LinkModel& model, const Grid& grid, unsigned threads);

}  // namespace skylink
