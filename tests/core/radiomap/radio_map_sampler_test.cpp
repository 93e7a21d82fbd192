// Tests of the radio map's samplers against the exact model on the same positions: the
// refined map (border table at cell borders and hole edges, bicubic elsewhere) places every
// handover and every disconnection where the exact model does, with and without hysteresis;
// the bilinear map (radio_map.refine false) hands every border sample to the exact model.
// The area is cut to 2 km so the 5 m map builds in a few seconds.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "skylink/mission/exact_sampler.hpp"
#include "skylink/network/hex_layout.hpp"
#include "skylink/radiomap/border_table.hpp"
#include "skylink/radiomap/radio_map.hpp"

namespace skylink {
namespace {

constexpr double kHeight_m = 150.0;

Scenario small_scenario(bool refine) {
  Scenario s;
  s.network.area_m = {2000.0, 2000.0};
  s.radio_map.step_m = 5.0;
  s.radio_map.refine = refine;
  s.radio_map.cache_dir = "none";
  return s;
}

struct Comparison {
  std::size_t samples = 0;
  std::size_t serving_differences = 0;
  std::size_t connectivity_flips = 0;
  double rate_rel_sum = 0.0;
  double rate_rel_max = 0.0;
};

// Straight east-west and north-south flights across the area every 97 m, a sample every
// 0.7 m (off the grid), each sampler fed its own previous serving cell.
Comparison compare(LinkSampler& map, LinkSampler& exact) {
  Comparison c;
  for (int axis = 0; axis < 2; ++axis) {
    for (double across_m = -950.0; across_m <= 950.0; across_m += 97.0) {
      std::int32_t map_serving = -1, exact_serving = -1;
      for (double along_m = -995.0; along_m <= 995.0; along_m += 0.7) {
        const Position3 p = axis == 0 ? Position3{along_m, across_m, kHeight_m}
                                      : Position3{across_m, along_m, kHeight_m};
        const LinkState m = map.sample(c.samples, p, map_serving);
        const LinkState e = exact.sample(c.samples, p, exact_serving);
        map_serving = m.serving;
        exact_serving = e.serving;
        ++c.samples;
        c.serving_differences += m.serving != e.serving ? 1 : 0;
        c.connectivity_flips += m.disconnected != e.disconnected ? 1 : 0;
        const double rel = std::abs(m.rate_bps - e.rate_bps) / e.rate_bps;
        c.rate_rel_sum += rel;
        c.rate_rel_max = std::max(c.rate_rel_max, rel);
      }
    }
  }
  return c;
}

class RadioMapSamplerTest : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    for (bool refine : {false, true}) {
      const Scenario s = small_scenario(refine);
      auto& m = refine ? refined_ : bilinear_;
      m.model = std::make_unique<LinkModel>(s, make_hex_layout(s.network, s.antenna));
      m.map = load_or_build_radio_map(s, *m.model, kHeight_m, 2);
    }
  }
  static void TearDownTestSuite() {
    refined_ = {};
    bilinear_ = {};
  }

  struct World {
    std::unique_ptr<LinkModel> model;
    std::shared_ptr<const RadioMap> map;
  };
  static World refined_, bilinear_;
};

RadioMapSamplerTest::World RadioMapSamplerTest::refined_;
RadioMapSamplerTest::World RadioMapSamplerTest::bilinear_;

TEST_F(RadioMapSamplerTest, RefinedMapPlacesBordersAsTheExactModel) {
  RadioMapSampler map(refined_.map, *refined_.model, 0.0);
  ExactSampler exact(*refined_.model, 0.0);
  const Comparison c = compare(map, exact);
  EXPECT_EQ(c.serving_differences, 0U);
  EXPECT_EQ(c.connectivity_flips, 0U);
  // The border table answered border samples, and almost none went to the exact model.
  EXPECT_GT(map.border_samples(), c.samples / 50);
  EXPECT_LT(map.exact_samples(), c.samples / 200);
}

TEST_F(RadioMapSamplerTest, RefinedMapIsNoLessAccurateThanTheBilinearMap) {
  RadioMapSampler refined(refined_.map, *refined_.model, 0.0);
  RadioMapSampler bilinear(bilinear_.map, *bilinear_.model, 0.0);
  ExactSampler exact(*refined_.model, 0.0);
  const Comparison r = compare(refined, exact);
  const Comparison b = compare(bilinear, exact);
  EXPECT_LT(r.rate_rel_sum, b.rate_rel_sum);
  EXPECT_LE(r.rate_rel_max, b.rate_rel_max);
}

TEST_F(RadioMapSamplerTest, RefinedMapKeepsTheHysteresisRule) {
  RadioMapSampler map(refined_.map, *refined_.model, 3.0);
  ExactSampler exact(*refined_.model, 3.0);
  const Comparison c = compare(map, exact);
  EXPECT_EQ(c.serving_differences, 0U);
  EXPECT_EQ(c.connectivity_flips, 0U);
  EXPECT_GT(map.border_samples(), 0U);
}

TEST_F(RadioMapSamplerTest, BilinearMapEvaluatesBorderSquaresExactly) {
  EXPECT_TRUE(bilinear_.map->borders().empty());
  RadioMapSampler map(bilinear_.map, *bilinear_.model, 0.0);
  ExactSampler exact(*bilinear_.model, 0.0);
  const Comparison c = compare(map, exact);
  EXPECT_EQ(c.serving_differences, 0U);
  EXPECT_EQ(map.border_samples(), 0U);
  EXPECT_GT(map.exact_samples(), c.samples / 50);
}

TEST_F(RadioMapSamplerTest, BothMapsShareTheGrid) {
  const Grid& a = refined_.map->grid();
  const Grid& b = bilinear_.map->grid();
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t k = 0; k < a.points.size(); ++k) {
    ASSERT_EQ(a.points[k].serving, b.points[k].serving) << k;
    ASSERT_EQ(a.points[k].rate_bps, b.points[k].rate_bps) << k;
  }
}

TEST_F(RadioMapSamplerTest, BorderSquaresHoldTheirCornersServingCells) {
  const Grid& grid = refined_.map->grid();
  const BorderTable& table = refined_.map->borders();
  const std::size_t sx = grid.spec.nx() - 1, sy = grid.spec.ny() - 1;
  ASSERT_EQ(table.squares(), sx * sy);
  std::size_t border_squares = 0, refined_candidates = 0;
  for (std::size_t j = 0; j < sy; ++j) {
    for (std::size_t i = 0; i < sx; ++i) {
      const std::size_t s = j * sx + i;
      const std::uint32_t n = table.begin[s + 1] - table.begin[s];
      if (!is_border_square(grid, i, j)) {
        EXPECT_EQ(n, 0U) << i << "," << j;
        continue;
      }
      ++border_squares;
      ASSERT_GE(n, 1U);
      ASSERT_LE(n, kMaxBorderCandidates);
      const BorderCandidate* c = table.candidates.data() + table.begin[s];
      for (std::uint32_t k = 1; k < n; ++k) EXPECT_LT(c[k - 1].cell, c[k].cell);
      for (const GridPoint* corner :
           {&grid.at(i, j), &grid.at(i + 1, j), &grid.at(i, j + 1), &grid.at(i + 1, j + 1)}) {
        bool found = false;
        for (std::uint32_t k = 0; k < n; ++k) found = found || c[k].cell == corner->serving;
        EXPECT_TRUE(found) << "square " << i << "," << j << " misses cell " << corner->serving;
      }
      for (std::uint32_t k = 0; k < n; ++k) refined_candidates += c[k].fine != kNoFineGrid;
    }
  }
  EXPECT_GT(border_squares, 0U);
  EXPECT_GT(refined_candidates, 0U);  // the area has coverage-hole edges
}

TEST_F(RadioMapSamplerTest, BorderTableDoesNotDependOnTheThreadCount) {
  const BorderTable one = build_border_table(*refined_.model, refined_.map->grid(), 1);
  const BorderTable& two = refined_.map->borders();
  ASSERT_EQ(one.begin, two.begin);
  ASSERT_EQ(one.candidates.size(), two.candidates.size());
  ASSERT_EQ(one.fine_rate_bps, two.fine_rate_bps);
  for (std::size_t k = 0; k < one.candidates.size(); ++k) {
    EXPECT_EQ(one.candidates[k].cell, two.candidates[k].cell);
    EXPECT_EQ(one.candidates[k].fine, two.candidates[k].fine);
    for (int corner = 0; corner < 4; ++corner) {
      EXPECT_EQ(one.candidates[k].rate_bps[corner], two.candidates[k].rate_bps[corner]);
    }
  }
}

}  // namespace
}  // namespace skylink
