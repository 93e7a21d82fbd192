// Tests of summarise_grid (radiomap/grid.hpp) on grids built by hand.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "skylink/radiomap/grid.hpp"

namespace skylink {
namespace {

Grid hand_grid(const GridSpec& spec, const std::vector<std::int32_t>& serving,
               const std::vector<bool>& disconnected) {
  Grid grid;
  grid.spec = spec;
  for (std::size_t n = 0; n < serving.size(); ++n) {
    GridPoint p;
    p.serving = serving[n];
    p.disconnected = disconnected[n];
    grid.points.push_back(p);
  }
  return grid;
}

// 4 x 3 points, 10 m apart. Serving cells, row j = 0 first (x to the right):
//   j = 0:  0 0 1 1     row changes 1
//   j = 1:  0 2 2 1     row changes 2
//   j = 2:  3 3 3 1     row changes 1
// Columns (j = 0, 1, 2): i = 0: 0 0 3 -> 1; i = 1: 0 2 3 -> 2; i = 2: 1 2 3 -> 2;
// i = 3: 1 1 1 -> 0. Handovers 4 + 5 = 9 over 3 * 3 + 4 * 2 = 17 segments of 10 m = 0.17 km:
// 9 / 0.17 = 52.941176 per km. Cells 0, 1, 2, 3 serve: 4. Disconnected 3 of 12 = 0.25.
TEST(SummariseGrid, HandBuiltGrid) {
  const GridSpec spec{0.0, 30.0, 0.0, 20.0, 10.0, 100.0};
  ASSERT_EQ(spec.nx(), 4u);
  ASSERT_EQ(spec.ny(), 3u);
  const Grid grid =
      hand_grid(spec, {0, 0, 1, 1, 0, 2, 2, 1, 3, 3, 3, 1},
                {false, true, false, false, false, false, true, false, false, false, false, true});
  const GridSummary summary = summarise_grid(grid);
  EXPECT_EQ(summary.handovers, 9u);
  EXPECT_DOUBLE_EQ(summary.flown_km, 0.17);
  EXPECT_NEAR(summary.handovers_per_km, 52.941176470588, 1e-9);
  EXPECT_EQ(summary.serving_cells, 4u);
  EXPECT_DOUBLE_EQ(summary.disconnected_fraction, 0.25);
}

TEST(SummariseGrid, UniformGridHasNoHandovers) {
  const GridSpec spec{0.0, 40.0, 0.0, 40.0, 20.0, 100.0};  // 3 x 3
  const Grid grid = hand_grid(spec, std::vector<std::int32_t>(9, 7), std::vector<bool>(9, true));
  const GridSummary summary = summarise_grid(grid);
  EXPECT_EQ(summary.handovers, 0u);
  EXPECT_EQ(summary.handovers_per_km, 0.0);
  EXPECT_DOUBLE_EQ(summary.flown_km, 0.24);  // 3 * 2 + 3 * 2 = 12 segments of 20 m
  EXPECT_EQ(summary.serving_cells, 1u);
  EXPECT_EQ(summary.disconnected_fraction, 1.0);
}

TEST(SummariseGrid, SingleRow) {
  // 5 x 1 points 100 m apart: 2 5 5 2 9 -> 3 changes over 4 segments = 0.4 km: 7.5 per km.
  const GridSpec spec{0.0, 400.0, 0.0, 0.0, 100.0, 100.0};
  const Grid grid = hand_grid(spec, {2, 5, 5, 2, 9}, {false, false, false, false, false});
  const GridSummary summary = summarise_grid(grid);
  EXPECT_EQ(summary.handovers, 3u);
  EXPECT_DOUBLE_EQ(summary.flown_km, 0.4);
  EXPECT_DOUBLE_EQ(summary.handovers_per_km, 7.5);
  EXPECT_EQ(summary.serving_cells, 3u);
  EXPECT_EQ(summary.disconnected_fraction, 0.0);
}

TEST(SummariseGrid, SinglePointFliesNowhere) {
  const GridSpec spec{0.0, 0.0, 0.0, 0.0, 10.0, 100.0};
  const Grid grid = hand_grid(spec, {4}, {true});
  const GridSummary summary = summarise_grid(grid);
  EXPECT_EQ(summary.handovers, 0u);
  EXPECT_EQ(summary.flown_km, 0.0);
  EXPECT_EQ(summary.handovers_per_km, 0.0);
  EXPECT_EQ(summary.serving_cells, 1u);
  EXPECT_EQ(summary.disconnected_fraction, 1.0);
}

}  // namespace
}  // namespace skylink
