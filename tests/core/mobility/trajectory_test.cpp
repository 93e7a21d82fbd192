// Tests of the arc-length parametrised polyline.
#include "skylink/mobility/trajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace skylink {
namespace {

TEST(Trajectory, LengthAndPositionsOfAnLPath) {
  // (0,0) -> (3,0) -> (3,4): legs of 3 m and 4 m.
  const Trajectory path({{0.0, 0.0}, {3.0, 0.0}, {3.0, 4.0}});
  EXPECT_DOUBLE_EQ(path.length_m(), 7.0);
  const Point2 a = path.position_at(1.5);
  EXPECT_DOUBLE_EQ(a.x_m, 1.5);
  EXPECT_DOUBLE_EQ(a.y_m, 0.0);
  const Point2 corner = path.position_at(3.0);
  EXPECT_DOUBLE_EQ(corner.x_m, 3.0);
  EXPECT_DOUBLE_EQ(corner.y_m, 0.0);
  const Point2 b = path.position_at(5.0);
  EXPECT_DOUBLE_EQ(b.x_m, 3.0);
  EXPECT_DOUBLE_EQ(b.y_m, 2.0);
  EXPECT_EQ(path.vertices().size(), 3u);
}

TEST(Trajectory, ClampsOutsideTheArcLength) {
  const Trajectory path({{1.0, 1.0}, {4.0, 5.0}});  // 5 m long
  EXPECT_DOUBLE_EQ(path.position_at(-2.0).x_m, 1.0);
  EXPECT_DOUBLE_EQ(path.position_at(9.0).y_m, 5.0);
  EXPECT_DOUBLE_EQ(path.position_at(5.0).x_m, 4.0);
}

TEST(Trajectory, ToleratesRepeatedVertices) {
  const Trajectory path({{0.0, 0.0}, {2.0, 0.0}, {2.0, 0.0}, {2.0, 2.0}});
  EXPECT_DOUBLE_EQ(path.length_m(), 4.0);
  EXPECT_DOUBLE_EQ(path.position_at(2.0).x_m, 2.0);
  EXPECT_DOUBLE_EQ(path.position_at(3.0).y_m, 1.0);
  const Trajectory point({{7.0, -1.0}});
  EXPECT_EQ(point.length_m(), 0.0);
  EXPECT_EQ(point.position_at(3.0).x_m, 7.0);
}

TEST(Trajectory, PositionsMoveAtUnitSpeedAlongArcLength) {
  const Trajectory path({{0.0, 0.0}, {10.0, 0.0}, {10.0, 10.0}, {0.0, 20.0}});
  for (int i = 0; i < 1000; ++i) {
    const double s = path.length_m() * i / 1000.0;
    const double h = path.length_m() / 1000.0;
    const Point2 p = path.position_at(s);
    const Point2 q = path.position_at(s + h);
    // Straight chords are at most the arc: |pq| <= h, equality away from the corners.
    EXPECT_LE(std::hypot(q.x_m - p.x_m, q.y_m - p.y_m), h * (1.0 + 1e-12));
  }
}

TEST(Trajectory, RejectsEmptyOrNonFinite) {
  EXPECT_THROW(Trajectory({}), std::invalid_argument);
  EXPECT_THROW(Trajectory({{0.0, 0.0}, {std::numeric_limits<double>::quiet_NaN(), 1.0}}),
               std::invalid_argument);
}

}  // namespace
}  // namespace skylink
