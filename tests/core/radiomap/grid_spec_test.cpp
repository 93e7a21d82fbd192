// Tests of GridSpec's point counts and coordinates (radiomap/grid.hpp).
#include <gtest/gtest.h>

#include "skylink/radiomap/grid.hpp"

namespace skylink {
namespace {

TEST(GridSpec, CountsIncludeBothEdges) {
  const GridSpec paper;  // -3000 .. 3000 in steps of 10 m: 6000 / 10 + 1 = 601 per axis
  EXPECT_EQ(paper.nx(), 601u);
  EXPECT_EQ(paper.ny(), 601u);
  EXPECT_EQ(paper.x(0), -3000.0);
  EXPECT_EQ(paper.x(600), 3000.0);
  EXPECT_EQ(paper.y(300), 0.0);

  GridSpec small{0.0, 100.0, -20.0, 30.0, 10.0, 60.0};  // 100 / 10 + 1 = 11; 50 / 10 + 1 = 6
  EXPECT_EQ(small.nx(), 11u);
  EXPECT_EQ(small.ny(), 6u);
  EXPECT_EQ(small.y(5), 30.0);
}

TEST(GridSpec, StepThatDoesNotDivideStopsInside) {
  // 6000 / 7 = 857.14: points at -3000 + 7 i for i = 0 .. 857, the last at 2999 m.
  const GridSpec s{-3000.0, 3000.0, -3000.0, 3000.0, 7.0, 150.0};
  EXPECT_EQ(s.nx(), 858u);
  EXPECT_EQ(s.x(857), 2999.0);
}

TEST(GridSpec, RoundingOfTheRatioDoesNotDropTheLastPoint) {
  // 0.3 / 0.1 = 2.9999999999999996 in doubles; the grid still has 0, 0.1, 0.2, 0.3.
  const GridSpec s{0.0, 0.3, 0.0, 0.7, 0.1, 50.0};
  EXPECT_EQ(s.nx(), 4u);
  EXPECT_EQ(s.ny(), 8u);  // 0.7 / 0.1 = 6.999999999999999
}

TEST(GridSpec, SinglePointGrid) {
  const GridSpec s{5.0, 5.0, -1.0, -1.0, 10.0, 50.0};
  EXPECT_EQ(s.nx(), 1u);
  EXPECT_EQ(s.ny(), 1u);
}

}  // namespace
}  // namespace skylink
