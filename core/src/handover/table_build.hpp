// What the a3 model's tables (neighbour_table.cpp, tile_powers.cpp, corner_states.cpp) share
// when they are built: the strongest cells of a point, and work split over threads.
#pragma once

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <thread>
#include <vector>

#include "skylink/link/cell_powers.hpp"

namespace skylink {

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

}  // namespace skylink
