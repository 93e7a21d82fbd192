// What the a3 model's tables (neighbour_table.cpp, tile_powers.cpp, corner_states.cpp) share
// when they are built: the strongest cells of a point, and work split over threads.
#pragma once

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <thread>
#include <vector>

#include "skylink/link/link_model.hpp"
#include "skylink/radiomap/grid.hpp"

namespace skylink {

// Bilinear interpolation over a square's corners (0, 0), (1, 0), (0, 1), (1, 1), at fx, fy in
// [0, 1]: the tables' values inside a tile or a sub-square.
template <class Corners>
double lerp2(double fx, double fy, const Corners& v) {
  return (v[0] * (1.0 - fx) + v[1] * fx) * (1.0 - fy) + (v[2] * (1.0 - fx) + v[3] * fx) * fy;
}

// The `keep` strongest cells by mean power into order[0, keep), ties to the lower index.
// order must have one slot per cell.
inline void rank_strongest(const CellPowers& powers, std::size_t keep,
                           std::vector<std::int32_t>& order) {
  std::iota(order.begin(), order.end(), 0);
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(keep), order.end(),
                    [&](std::int32_t a, std::int32_t b) {
                      const double pa = powers.mean_mW[a], pb = powers.mean_mW[b];
                      return pa > pb || (pa == pb && a < b);
                    });
}

// Runs work(first, step) on `threads` threads (at least one): the caller's items first,
// first + step, ... Each item is computed on its own, so the result does not depend on the
// thread count.
template <class Work>
void on_threads(unsigned threads, Work&& work) {
  const unsigned workers = std::max(1u, threads);
  std::vector<std::thread> pool;
  for (unsigned w = 1; w < workers; ++w)
    pool.emplace_back(work, std::size_t{w}, std::size_t{workers});
  work(std::size_t{0}, std::size_t{workers});
  for (auto& t : pool) t.join();
}

// At every point (i, j) of spec's grid, on `threads` threads: the network's powers there
// (in ws) and its `keep` strongest cells (order[0, keep)), for visit(i, j, ws, order).
template <class Visit>
void for_each_point_ranked(const LinkModel& model, const GridSpec& spec, std::size_t keep,
                           unsigned threads, Visit&& visit) {
  const std::size_t nx = spec.nx(), ny = spec.ny();
  on_threads(threads, [&](std::size_t first_row, std::size_t step) {
    LinkWorkspace ws = model.make_workspace();
    std::vector<std::int32_t> order(model.cell_count());
    for (std::size_t j = first_row; j < ny; j += step) {
      for (std::size_t i = 0; i < nx; ++i) {
        model.compute_powers({spec.x(i), spec.y(j), spec.height_m}, ws);
        rank_strongest(ws.powers, keep, order);
        visit(i, j, ws, static_cast<const std::vector<std::int32_t>&>(order));
      }
    }
  });
}

}  // namespace skylink
