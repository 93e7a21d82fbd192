// The a3 model's precomputed tables against the exact link model (docs/model.md Section
// 10.1): the tile powers (tile_powers.hpp) and the corner states (corner_states.hpp) equal
// the exact values at their corners and stay within their bounds inside, and answer only
// where they hold what they are asked.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

#include "a3_small_world.hpp"
#include "skylink/handover/corner_states.hpp"
#include "skylink/handover/tile_powers.hpp"
#include "skylink/mission/mission_world.hpp"
#include "skylink/mobility/random.hpp"

namespace skylink {
namespace {

const MissionWorld& world() {
  return test::a3_small_world();
}

std::shared_ptr<const MeasurementContext> context() {
  return world().measurement_context(world().scenario().uav.altitude_m);
}

double dB(double mW) {
  return 10.0 * std::log10(mW);
}

// Random points inside the tile grid, at the tables' height.
std::vector<Position3> random_points(const GridSpec& spec, int n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Position3> points;
  for (int k = 0; k < n; ++k) {
    points.push_back({rng.uniform(spec.x_min_m, spec.x_max_m),
                      rng.uniform(spec.y_min_m, spec.y_max_m), spec.height_m});
  }
  return points;
}

TEST(TilePowers, TheTablesAreBuiltWithFading) {
  // The default has fading; without it the measurements use exact powers (mission_world.cpp).
  ASSERT_TRUE(world().scenario().link.handover.fading);
  ASSERT_NE(context()->tile_powers, nullptr);
  ASSERT_NE(context()->corner_states, nullptr);
  Scenario no_fading = world().scenario();
  no_fading.link.handover.fading = false;
  const MissionWorld w(no_fading);
  EXPECT_EQ(w.measurement_context(no_fading.uav.altitude_m)->tile_powers, nullptr);
}

TEST(TilePowers, EqualTheExactPowersAtTheTileCorners) {
  const TilePowers& tiles = *context()->tile_powers;
  const NeighbourTable& table = tiles.table();
  const LinkModel& model = world().link_model();
  std::vector<double> los(64), nlos(64), p(64), exact_los(64), exact_nlos(64), exact_p(64);
  std::vector<std::int32_t> exact;
  std::size_t compared = 0;
  // Corner (i, j) of tile (i, j), a little inside so that the tile is the one asked.
  for (std::size_t j = 0; j + 1 < table.spec.ny(); j += 7) {
    for (std::size_t i = 0; i + 1 < table.spec.nx(); i += 7) {
      const Position3 corner{table.spec.x(i) + 1e-9, table.spec.y(j) + 1e-9, table.spec.height_m};
      const auto cells = tiles.powers_at(corner, los.data(), nlos.data(), p.data(), exact);
      model.state_powers_mW(corner, cells.data(), cells.size(), exact_los.data(), exact_nlos.data(),
                            exact_p.data());
      for (std::size_t k = 0; k < cells.size(); ++k) {
        if (std::find(exact.begin(), exact.end(), static_cast<std::int32_t>(k)) != exact.end()) {
          continue;
        }
        EXPECT_NEAR(dB(los[k]), dB(exact_los[k]), 1e-4) << "cell " << cells[k];
        EXPECT_NEAR(dB(nlos[k]), dB(exact_nlos[k]), 1e-4) << "cell " << cells[k];
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 500u);
}

TEST(TilePowers, InsideATileWithinTheCheckedTolerance) {
  // The build checks 9 points per tile; between them the error may exceed the tolerance a
  // little (bench/a3_shortcut_error: 0.25 dB at most on mission paths). Twice the
  // tolerance bounds it here.
  const TilePowers& tiles = *context()->tile_powers;
  const LinkModel& model = world().link_model();
  std::vector<double> los(64), nlos(64), p(64), exact_los(64), exact_nlos(64), exact_p(64);
  std::vector<std::int32_t> exact;
  double worst_dB = 0.0;
  std::size_t interpolated = 0, left_exact = 0;
  for (const Position3& point : random_points(tiles.table().spec, 2000, 3)) {
    const auto cells = tiles.powers_at(point, los.data(), nlos.data(), p.data(), exact);
    model.state_powers_mW(point, cells.data(), cells.size(), exact_los.data(), exact_nlos.data(),
                          exact_p.data());
    left_exact += exact.size();
    for (std::size_t k = 0; k < cells.size(); ++k) {
      if (std::find(exact.begin(), exact.end(), static_cast<std::int32_t>(k)) != exact.end()) {
        continue;
      }
      ++interpolated;
      worst_dB = std::max(worst_dB, std::abs(dB(los[k]) - dB(exact_los[k])));
    }
  }
  EXPECT_GT(interpolated, 4 * left_exact) << "most entries are interpolated";
  EXPECT_GT(left_exact, 0u) << "antenna nulls leave some entries to the exact model";
  EXPECT_LT(worst_dB, 2.0 * TilePowers::kTolerance_dB);
  EXPECT_GT(tiles.exact_fraction(), 0.0);
  EXPECT_LT(tiles.exact_fraction(), 0.2);
}

// The cells of a point by mean power, strongest first.
std::vector<std::int32_t> ranked_cells(const LinkModel& model, LinkWorkspace& ws,
                                       const Position3& p) {
  model.compute_powers(p, ws);
  std::vector<std::int32_t> order(model.cell_count());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) {
    return ws.powers.mean_mW[a] > ws.powers.mean_mW[b];
  });
  return order;
}

TEST(CornerStates, EqualTheExactStateAtATileCorner) {
  const CornerStates& states = *context()->corner_states;
  const GridSpec& spec = context()->neighbours->spec;
  const LinkModel& model = world().link_model();
  LinkWorkspace ws = model.make_workspace();
  std::size_t compared = 0;
  for (std::size_t j = 2; j + 1 < spec.ny(); j += 11) {
    for (std::size_t i = 2; i + 1 < spec.nx(); i += 11) {
      const Position3 corner{spec.x(i), spec.y(j), spec.height_m};
      const auto order = ranked_cells(model, ws, corner);
      for (std::size_t r = 0; r < 3; ++r) {
        LinkState state;
        if (!states.state(corner, order[r], state)) continue;  // a neighbouring corner lacks it
        const LinkMetrics exact = model.metrics(ws, static_cast<std::size_t>(order[r]));
        EXPECT_NEAR(state.sinr_dB, exact.sinr_dB, 1e-5);
        EXPECT_NEAR(state.rate_bps, exact.rate_bps, 1e-6 * exact.rate_bps);
        EXPECT_EQ(state.disconnected, exact.disconnected);
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 100u);
}

TEST(CornerStates, AnswerOnlyForCellsTheyHoldAndKeepConnectivity) {
  const CornerStates& states = *context()->corner_states;
  const GridSpec& spec = context()->neighbours->spec;
  const LinkModel& model = world().link_model();
  LinkWorkspace ws = model.make_workspace();
  std::size_t answered = 0, asked = 0;
  double worst_sinr_dB = 0.0;
  for (const Position3& point : random_points(spec, 1500, 5)) {
    const auto order = ranked_cells(model, ws, point);
    for (std::size_t r = 1; r < 4; ++r) {
      ++asked;
      LinkState state;
      if (!states.state(point, order[r], state)) continue;
      ++answered;
      const LinkMetrics exact = model.metrics(ws, static_cast<std::size_t>(order[r]));
      EXPECT_EQ(state.serving, order[r]);
      EXPECT_EQ(state.disconnected, exact.disconnected) << "at " << point.x_m << ", " << point.y_m;
      worst_sinr_dB = std::max(worst_sinr_dB, std::abs(state.sinr_dB - exact.sinr_dB));
    }
    // A cell far down the ranking is not held at the corners.
    LinkState state;
    EXPECT_FALSE(states.state(point, order.back(), state));
  }
  EXPECT_GT(answered, asked * 9 / 10);
  EXPECT_LT(worst_sinr_dB, 3.0);
  // Another height is not the table's.
  LinkState state;
  const Position3 elsewhere{0.0, 0.0, spec.height_m + 10.0};
  EXPECT_FALSE(states.state(elsewhere, ranked_cells(model, ws, elsewhere)[0], state));
}

}  // namespace
}  // namespace skylink
