// The cells a UAV measures near each point of the area, for the a3 model (docs/model.md
// Section 10.1). A UE measures the serving cell and the strongest cells it detects
// (TS 36.133 Section 8.1.2.2: at least 8 per carrier); finding them among every cell of the
// network at every 40 ms would cost a full network evaluation per measurement. The table
// keeps, for every square tile of the area, the union of the strongest cells by mean
// received power at the tile's four corners; a measurement then ranks only those.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "skylink/link/link_model.hpp"
#include "skylink/radiomap/grid.hpp"

namespace skylink {

// The tiles' side: five radio-map squares of the default 5 m, small against the distance
// over which cells' ranks change.
inline constexpr double kNeighbourTile_m = 25.0;

// Where a point falls among the tiles: tile (i, j), its index j * (nx - 1) + i, and the
// point's offsets fx, fy in [0, 1] from the tile's corner (i, j).
struct TilePosition {
  std::size_t i = 0, j = 0, tile = 0;
  double fx = 0.0, fy = 0.0;
};

// The tile holding (x, y) on the corner grid spec of nx by ny points; a point on the area's
// edge or a rounding error outside it reads the nearest tile.
TilePosition locate_tile(const GridSpec& spec, std::size_t nx, std::size_t ny, double x_m,
                         double y_m);
inline TilePosition locate_tile(const GridSpec& spec, double x_m, double y_m) {
  return locate_tile(spec, spec.nx(), spec.ny(), x_m, y_m);
}

struct NeighbourTable {
  GridSpec spec;                     // tile corners: the grid's points
  std::vector<std::uint32_t> begin;  // per tile (j * (nx - 1) + i), CSR into cells
  std::vector<std::int32_t> cells;   // sorted by cell index within a tile
  std::size_t max_cells_per_tile = 0;

  // The candidates of the tile holding (x, y); a point on the area's edge or a rounding
  // error outside it reads the nearest tile.
  std::span<const std::int32_t> cells_at(double x_m, double y_m) const;
  std::size_t memory_bytes() const {
    return begin.size() * sizeof(std::uint32_t) + cells.size() * sizeof(std::int32_t);
  }
};

// Strongest `per_corner` cells at every corner of spec's grid (exact mean powers), merged per
// tile. Independent of the thread count.
NeighbourTable build_neighbour_table(const LinkModel& model, const GridSpec& spec,
                                     std::size_t per_corner, unsigned threads);

}  // namespace skylink
