// A regular grid of link evaluations at one height: the data behind `skylink map`
// (paper Fig. 2a and 2b) and behind the radio map cache used by missions.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "skylink/link/link_model.hpp"

namespace skylink {

struct GridSpec {
  double x_min_m = -3000.0;
  double x_max_m = 3000.0;
  double y_min_m = -3000.0;
  double y_max_m = 3000.0;
  double step_m = 10.0;
  double height_m = 150.0;

  std::size_t nx() const;  // points per row, x_min .. x_max inclusive
  std::size_t ny() const;
  double x(std::size_t i) const { return x_min_m + static_cast<double>(i) * step_m; }
  double y(std::size_t j) const { return y_min_m + static_cast<double>(j) * step_m; }
};

// One grid point, the probe columns in compact form.
// 32 bytes: the flag sits in the padding before the doubles.
struct GridPoint {
  std::int32_t serving = 0;  // index into LinkModel::cells()
  float rx_dBm = 0.0f;
  float sinr_dB = 0.0f;
  bool disconnected = false;
  double se_bps_per_Hz = 0.0;
  double rate_bps = 0.0;
};
static_assert(sizeof(GridPoint) == 32);

struct Grid {
  GridSpec spec;
  std::vector<GridPoint> points;  // row-major: index j * nx + i

  const GridPoint& at(std::size_t i, std::size_t j) const { return points[j * spec.nx() + i]; }
};

// Progress callback: points done so far, total points. Called from one thread at a time.
using GridProgress = std::function<void(std::size_t done, std::size_t total)>;

// Evaluates every grid point with the exact model on `threads` threads. Each point is
// computed independently, so the result does not depend on the thread count.
Grid evaluate_grid(const LinkModel& model, const GridSpec& spec, unsigned threads,
                   const GridProgress& progress = {});

struct GridSummary {
  double disconnected_fraction = 0.0;
  std::size_t serving_cells = 0;  // distinct cells serving at least one point
  double handovers_per_km = 0.0;  // serving-cell changes per km along rows and columns
  std::size_t handovers = 0;
  double flown_km = 0.0;
};

GridSummary summarise_grid(const Grid& grid);

}  // namespace skylink
