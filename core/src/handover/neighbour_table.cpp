#include "skylink/handover/neighbour_table.hpp"

#include <algorithm>
#include <numeric>
#include <thread>

#include "table_build.hpp"

namespace skylink {

TilePosition locate_tile(const GridSpec& spec, std::size_t nx, std::size_t ny, double x_m,
                         double y_m) {
  const std::size_t sx = nx - 1, sy = ny - 1;
  const double gx = std::clamp((x_m - spec.x_min_m) / spec.step_m, 0.0, static_cast<double>(sx));
  const double gy = std::clamp((y_m - spec.y_min_m) / spec.step_m, 0.0, static_cast<double>(sy));
  TilePosition t;
  t.i = std::min(static_cast<std::size_t>(gx), sx - 1);
  t.j = std::min(static_cast<std::size_t>(gy), sy - 1);
  t.tile = t.j * sx + t.i;
  t.fx = gx - static_cast<double>(t.i);
  t.fy = gy - static_cast<double>(t.j);
  return t;
}

std::span<const std::int32_t> NeighbourTable::cells_at(double x_m, double y_m) const {
  const std::size_t tile = locate_tile(spec, x_m, y_m).tile;
  return {cells.data() + begin[tile], cells.data() + begin[tile + 1]};
}

NeighbourTable build_neighbour_table(const LinkModel& model, const GridSpec& spec,
                                     std::size_t per_corner, unsigned threads) {
  const std::size_t nx = spec.nx(), ny = spec.ny();
  const std::size_t keep = std::min(per_corner, model.cell_count());
  // The strongest `keep` cells of every corner point, row-major.
  std::vector<std::int32_t> strongest(nx * ny * keep);
  for_each_point_ranked(model, spec, keep, threads,
                        [&](std::size_t i, std::size_t j, const LinkWorkspace& /*ws*/,
                            const std::vector<std::int32_t>& order) {
                          std::copy_n(
                              order.begin(), keep,
                              strongest.begin() + static_cast<std::ptrdiff_t>((j * nx + i) * keep));
                        });

  NeighbourTable table;
  table.spec = spec;
  const std::size_t sx = nx - 1, sy = ny - 1;
  table.begin.reserve(sx * sy + 1);
  table.begin.push_back(0);
  std::vector<std::int32_t> tile;
  for (std::size_t j = 0; j < sy; ++j) {
    for (std::size_t i = 0; i < sx; ++i) {
      tile.clear();
      for (const std::size_t corner :
           {j * nx + i, j * nx + i + 1, (j + 1) * nx + i, (j + 1) * nx + i + 1}) {
        const auto first = strongest.begin() + static_cast<std::ptrdiff_t>(corner * keep);
        tile.insert(tile.end(), first, first + static_cast<std::ptrdiff_t>(keep));
      }
      std::sort(tile.begin(), tile.end());
      tile.erase(std::unique(tile.begin(), tile.end()), tile.end());
      table.cells.insert(table.cells.end(), tile.begin(), tile.end());
      table.max_cells_per_tile = std::max(table.max_cells_per_tile, tile.size());
      table.begin.push_back(static_cast<std::uint32_t>(table.cells.size()));
    }
  }
  return table;
}

}  // namespace skylink
