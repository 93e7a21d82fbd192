// The mean received powers of each neighbour-table tile's candidates, interpolated from the
// tile's corners, for the a3 model's measurements (docs/model.md Section 10.1).
//
// A measurement ranks its candidates by mean power at every path sample; evaluating each
// candidate's antenna gain and path loss there (LinkModel::state_powers_mW) was a fifth of an
// a3 mission. The table holds each candidate's LoS and NLoS power in dB and its LoS
// probability at the tile's four corners (exact, from state_powers_mW) and interpolates them
// bilinearly inside the tile. The interpolation is checked when the table is built: an
// entry whose interpolated powers miss the exact ones by more than kTolerance_dB at any of
// 9 points inside the tile (an antenna null between the corners) is evaluated exactly at
// every sample instead. bench/a3_shortcut_error measures the error, bench/a3_statistics the
// handover statistics (docs/performance.md).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "skylink/handover/neighbour_table.hpp"
#include "skylink/link/link_model.hpp"

namespace skylink {

class TilePowers {
 public:
  // Corner powers of every tile's candidates; independent of the thread count.
  TilePowers(const LinkModel& model, std::shared_ptr<const NeighbourTable> table, unsigned threads);

  const NeighbourTable& table() const { return *table_; }

  // The candidates of the tile holding p, and their interpolated powers: los_mW[k],
  // nlos_mW[k], los_probability[k] for the k-th candidate (each array as long as the span).
  // The entries that failed the build's check are left to the caller, who evaluates them
  // exactly: their k go to `exact`.
  std::span<const std::int32_t> powers_at(const Position3& p, double* los_mW, double* nlos_mW,
                                          double* los_probability,
                                          std::vector<std::int32_t>& exact) const;

  // The fraction of entries evaluated exactly.
  double exact_fraction() const;
  std::size_t memory_bytes() const;

  // The check at build time: the interpolated powers within this of the exact ones at
  // 9 points inside the tile, else the entry is evaluated exactly.
  static constexpr double kTolerance_dB = 0.25;
  static constexpr double kTolerance_probability = 0.01;

 private:
  using Corners = std::array<float, 4>;  // at (i, j), (i + 1, j), (i, j + 1), (i + 1, j + 1)

  std::shared_ptr<const NeighbourTable> table_;
  std::size_t nx_, ny_;  // the table's corner grid
  // One per entry of table_->cells.
  std::vector<Corners> los_dB_;
  // Empty when every link of the table is LoS at every corner (h_u >= 100 m): then NLoS
  // equals LoS and the probability is 1.
  std::vector<Corners> nlos_dB_;
  std::vector<Corners> los_probability_;
  std::vector<std::uint8_t> exact_;  // per entry: failed the check

  static bool within_tolerance(double fx, double fy, const Corners& los_dB, const Corners& nlos_dB,
                               const Corners& probability, double los_mW, double nlos_mW, double p);
};

}  // namespace skylink
