// Tests of the random-direction mobility pattern (3GPP TR 36.777, Sky Limits Section II-A).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>

#include "skylink/common/units.hpp"
#include "skylink/mobility/trajectory.hpp"

namespace skylink {
namespace {

MissionConfig mission_with(const std::string& boundary) {
  MissionConfig mission;
  mission.boundary = boundary;
  return mission;
}

constexpr std::array<double, 2> kArea_m{6000.0, 6000.0};

bool inside(const Point2& p, const std::array<double, 2>& area_m) {
  return std::abs(p.x_m) <= 0.5 * area_m[0] && std::abs(p.y_m) <= 0.5 * area_m[1];
}

class BothRules : public ::testing::TestWithParam<std::string> {};

TEST_P(BothRules, LengthIsThePathLength) {
  MissionConfig mission = mission_with(GetParam());
  for (double path : {10'000.0, 12'345.678, 900.0}) {
    mission.path_length_m = path;
    for (std::uint64_t seed = 0; seed < 50; ++seed) {
      const Trajectory t = make_random_direction_trajectory(mission, kArea_m, seed);
      EXPECT_NEAR(t.length_m(), path, 1e-9) << "seed " << seed;
    }
  }
}

TEST_P(BothRules, StaysInsideTheArea) {
  // A small area forces many edge encounters: 10 km of path in 1.5 km x 1 km.
  const std::array<double, 2> area{1500.0, 1000.0};
  const MissionConfig mission = mission_with(GetParam());
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    const Trajectory t = make_random_direction_trajectory(mission, area, seed);
    for (const Point2& v : t.vertices()) ASSERT_TRUE(inside(v, area)) << "seed " << seed;
    for (int i = 0; i < 10'000; ++i) {
      const Point2 p = t.position_at(t.length_m() * i / 9'999.0);
      ASSERT_TRUE(inside(p, area)) << "seed " << seed << " point " << i;
    }
  }
}

TEST_P(BothRules, SameSeedSamePathOtherSeedOtherPath) {
  const MissionConfig mission = mission_with(GetParam());
  const Trajectory a = make_random_direction_trajectory(mission, kArea_m, 17);
  const Trajectory b = make_random_direction_trajectory(mission, kArea_m, 17);
  const Trajectory c = make_random_direction_trajectory(mission, kArea_m, 18);
  ASSERT_EQ(a.vertices().size(), b.vertices().size());
  for (std::size_t i = 0; i < a.vertices().size(); ++i) {
    EXPECT_EQ(a.vertices()[i].x_m, b.vertices()[i].x_m);
    EXPECT_EQ(a.vertices()[i].y_m, b.vertices()[i].y_m);
  }
  EXPECT_NE(a.vertices().front().x_m, c.vertices().front().x_m);
  EXPECT_NE(a.vertices().back().y_m, c.vertices().back().y_m);
}

TEST_P(BothRules, LegDirectionsAreUniform) {
  // An area so large that no leg meets an edge: every segment is one leg. 8 seeds x 1000 legs
  // in 8 direction bins, 1000 expected each. Chi-square with 7 degrees of freedom: the 99.99 %
  // quantile is 29.9; the threshold 35 is generous, the seed fixed.
  MissionConfig mission = mission_with(GetParam());
  mission.path_length_m = 1e6;
  const std::array<double, 2> area{1e9, 1e9};
  std::array<int, 8> bins{};
  int legs = 0;
  for (std::uint64_t seed = 100; seed < 108; ++seed) {
    const Trajectory t = make_random_direction_trajectory(mission, area, seed);
    const auto& v = t.vertices();
    ASSERT_EQ(v.size(), 1001u);
    for (std::size_t i = 1; i < v.size(); ++i) {
      const double angle = std::atan2(v[i].y_m - v[i - 1].y_m, v[i].x_m - v[i - 1].x_m);
      const auto bin = static_cast<std::size_t>(std::floor((angle + kPi) / (2.0 * kPi) * 8.0));
      ++bins[std::min<std::size_t>(bin, 7)];
      ++legs;
    }
  }
  const double expected = legs / 8.0;
  double chi_square = 0.0;
  for (int count : bins) chi_square += (count - expected) * (count - expected) / expected;
  EXPECT_LT(chi_square, 35.0);
}

TEST_P(BothRules, StartIsUniformOverTheArea) {
  // Mean of 2000 starts in [-3000, 3000]: standard error 6000 / sqrt(12 * 2000) = 38.7 m.
  const MissionConfig mission = mission_with(GetParam());
  double sum_x = 0.0;
  double sum_y = 0.0;
  for (std::uint64_t seed = 0; seed < 2000; ++seed) {
    MissionConfig short_mission = mission;
    short_mission.path_length_m = 1.0;
    const Point2 start =
        make_random_direction_trajectory(short_mission, kArea_m, seed).vertices().front();
    sum_x += start.x_m;
    sum_y += start.y_m;
  }
  EXPECT_NEAR(sum_x / 2000.0, 0.0, 5.0 * 38.7);
  EXPECT_NEAR(sum_y / 2000.0, 0.0, 5.0 * 38.7);
}

TEST(RandomDirection, StartOfSeedOneIsPinned) {
  // Recorded from this implementation: the start uses only mt19937_64 bits and our own
  // conversion (no libm), so it is the same on every platform. A change means the random
  // stream changed, which silently changes every mission.
  const Trajectory t = make_random_direction_trajectory(MissionConfig{}, kArea_m, 1);
  EXPECT_EQ(t.vertices().front().x_m, -1465.4569233921177);
  EXPECT_EQ(t.vertices().front().y_m, -2200.6997805456626);
}

INSTANTIATE_TEST_SUITE_P(RandomDirection, BothRules, ::testing::Values("reflect", "redraw"));

// Indices of the vertices that lie on an edge of the area (never the first or last).
std::vector<std::size_t> edge_vertices(const std::vector<Point2>& v,
                                       const std::array<double, 2>& area) {
  std::vector<std::size_t> on_edge;
  for (std::size_t i = 1; i + 1 < v.size(); ++i) {
    if (std::abs(v[i].x_m) == 0.5 * area[0] || std::abs(v[i].y_m) == 0.5 * area[1]) {
      on_edge.push_back(i);
    }
  }
  return on_edge;
}

TEST(RandomDirection, ReflectMirrorsTheMotionAtTheEdge) {
  // At a reflection the component along the edge is kept and the normal one flips.
  const std::array<double, 2> area{1500.0, 1000.0};
  const Trajectory t = make_random_direction_trajectory(mission_with("reflect"), area, 5);
  const auto& v = t.vertices();
  const auto on_edge = edge_vertices(v, area);
  ASSERT_GT(on_edge.size(), 3u);
  for (std::size_t i : on_edge) {
    const double in_x = v[i].x_m - v[i - 1].x_m;
    const double in_y = v[i].y_m - v[i - 1].y_m;
    const double out_x = v[i + 1].x_m - v[i].x_m;
    const double out_y = v[i + 1].y_m - v[i].y_m;
    const double in_norm = std::hypot(in_x, in_y);
    const double out_norm = std::hypot(out_x, out_y);
    const bool vertical_edge = std::abs(v[i].x_m) == 0.5 * area[0];
    if (vertical_edge) {
      EXPECT_NEAR(out_x / out_norm, -in_x / in_norm, 1e-9) << i;
      EXPECT_NEAR(out_y / out_norm, in_y / in_norm, 1e-9) << i;
    } else {
      EXPECT_NEAR(out_x / out_norm, in_x / in_norm, 1e-9) << i;
      EXPECT_NEAR(out_y / out_norm, -in_y / in_norm, 1e-9) << i;
    }
  }
}

TEST(RandomDirection, RedrawLeavesTheEdgeInwards) {
  const std::array<double, 2> area{1500.0, 1000.0};
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const Trajectory t = make_random_direction_trajectory(mission_with("redraw"), area, seed);
    const auto& v = t.vertices();
    for (std::size_t i : edge_vertices(v, area)) {
      const double out_x = v[i + 1].x_m - v[i].x_m;
      const double out_y = v[i + 1].y_m - v[i].y_m;
      if (v[i].x_m == 0.5 * area[0]) {
        EXPECT_LE(out_x, 0.0) << i;
      }
      if (v[i].x_m == -0.5 * area[0]) {
        EXPECT_GE(out_x, 0.0) << i;
      }
      if (v[i].y_m == 0.5 * area[1]) {
        EXPECT_LE(out_y, 0.0) << i;
      }
      if (v[i].y_m == -0.5 * area[1]) {
        EXPECT_GE(out_y, 0.0) << i;
      }
    }
  }
}

TEST(RandomDirection, RejectsBadInput) {
  MissionConfig mission;
  mission.boundary = "wrap";
  EXPECT_THROW(make_random_direction_trajectory(mission, kArea_m, 1), std::invalid_argument);
  mission = MissionConfig{};
  mission.leg_length_m = 0.0;
  EXPECT_THROW(make_random_direction_trajectory(mission, kArea_m, 1), std::invalid_argument);
  mission = MissionConfig{};
  EXPECT_THROW(make_random_direction_trajectory(mission, {0.0, 100.0}, 1), std::invalid_argument);
}

}  // namespace
}  // namespace skylink
