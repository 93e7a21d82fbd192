// The a3 model's neighbour table (neighbour_table.hpp): per tile, the union of the strongest
// cells at its four corners, from which a measurement ranks its candidates.
#include "skylink/handover/neighbour_table.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>

#include "a3_small_world.hpp"
#include "skylink/mission/mission_world.hpp"
#include "skylink/mobility/random.hpp"
#include "skylink/radiomap/radio_map.hpp"

namespace skylink {
namespace {

const MissionWorld& world() {
  return test::a3_small_world();
}

GridSpec tile_spec(double step_m) {
  GridSpec spec = radio_map_spec(world().scenario(), world().scenario().uav.altitude_m);
  spec.step_m = step_m;
  return spec;
}

std::size_t tile_of(const NeighbourTable& table, std::span<const std::int32_t> cells) {
  const auto offset = static_cast<std::size_t>(cells.data() - table.cells.data());
  const auto it = std::find(table.begin.begin(), table.begin.end(), offset);
  EXPECT_NE(it, table.begin.end());
  return static_cast<std::size_t>(it - table.begin.begin());
}

TEST(NeighbourTable, HoldsTheStrongestCellOfEveryPoint) {
  const double h_m = world().scenario().uav.altitude_m;
  const auto context = world().measurement_context(h_m);
  const NeighbourTable& table = *context->neighbours;
  const LinkModel& model = world().link_model();
  LinkWorkspace ws = model.make_workspace();
  Rng rng(11);
  const GridSpec& spec = table.spec;
  for (int n = 0; n < 400; ++n) {
    const Position3 p{rng.uniform(spec.x_min_m, spec.x_max_m),
                      rng.uniform(spec.y_min_m, spec.y_max_m), h_m};
    model.compute_powers(p, ws);
    const auto strongest = static_cast<std::int32_t>(model.strongest(ws.powers));
    const auto cells = table.cells_at(p.x_m, p.y_m);
    EXPECT_NE(std::find(cells.begin(), cells.end(), strongest), cells.end())
        << "cell " << strongest << " at (" << p.x_m << ", " << p.y_m << ")";
  }
}

TEST(NeighbourTable, DoesNotDependOnTheThreadCount) {
  const GridSpec spec = tile_spec(50.0);
  const NeighbourTable one = build_neighbour_table(world().link_model(), spec, 9, 1);
  const NeighbourTable three = build_neighbour_table(world().link_model(), spec, 9, 3);
  EXPECT_EQ(one.begin, three.begin);
  EXPECT_EQ(one.cells, three.cells);
}

TEST(NeighbourTable, CellsOfATileAreSortedAndUnique) {
  const GridSpec spec = tile_spec(25.0);
  const std::size_t per_corner = 9;
  const NeighbourTable table = build_neighbour_table(world().link_model(), spec, per_corner, 2);
  const std::size_t tiles = (spec.nx() - 1) * (spec.ny() - 1);
  ASSERT_EQ(table.begin.size(), tiles + 1);
  EXPECT_EQ(table.begin.front(), 0u);
  EXPECT_EQ(table.begin.back(), table.cells.size());
  for (std::size_t t = 0; t < tiles; ++t) {
    const auto first = table.cells.begin() + table.begin[t];
    const auto last = table.cells.begin() + table.begin[t + 1];
    const auto n = static_cast<std::size_t>(last - first);
    // At least one corner's cells, at most all four corners' without overlap.
    EXPECT_GE(n, per_corner) << "tile " << t;
    EXPECT_LE(n, 4 * per_corner) << "tile " << t;
    EXPECT_EQ(std::adjacent_find(first, last, std::greater_equal<>()), last)
        << "tile " << t << " not strictly increasing";
    for (auto c = first; c != last; ++c) {
      EXPECT_GE(*c, 0);
      EXPECT_LT(static_cast<std::size_t>(*c), world().link_model().cell_count());
    }
  }
}

TEST(NeighbourTable, PointsOnTheEdgeReadTheEdgeTile) {
  const GridSpec spec = tile_spec(25.0);
  const NeighbourTable table = build_neighbour_table(world().link_model(), spec, 9, 2);
  const std::size_t sx = spec.nx() - 1, sy = spec.ny() - 1;
  auto tile = [&](double x_m, double y_m) { return tile_of(table, table.cells_at(x_m, y_m)); };
  EXPECT_EQ(tile(spec.x_min_m, spec.y_min_m), 0u);
  EXPECT_EQ(tile(spec.x_max_m, spec.y_min_m), sx - 1);
  EXPECT_EQ(tile(spec.x_min_m, spec.y_max_m), (sy - 1) * sx);
  EXPECT_EQ(tile(spec.x_max_m, spec.y_max_m), sy * sx - 1);
  // A rounding error outside the area reads the nearest tile.
  EXPECT_EQ(tile(spec.x_max_m + 1e-9, spec.y_max_m + 1e-9), sy * sx - 1);
  EXPECT_EQ(tile(spec.x_min_m - 1e-9, spec.y_min_m - 1e-9), 0u);
  // Inside: the tile whose lower-left corner is at or below the point; a point on an inner
  // grid line reads the tile above it.
  EXPECT_EQ(tile(spec.x(3) + 1.0, spec.y(5) + 24.0), 5 * sx + 3);
  EXPECT_EQ(tile(spec.x(3), spec.y(5)), 5 * sx + 3);
  EXPECT_EQ(tile(spec.x(sx) - 1.0, spec.y(2) + 1.0), 2 * sx + sx - 1);
}

}  // namespace
}  // namespace skylink
