// Tests of the bandit's speed set, Sky Limits paper Section IV-A.
#include "skylink/mobility/speed_set.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace skylink {
namespace {

TEST(SpeedSet, PaperDefaultIsOneToThirty) {
  const std::vector<double> speeds = make_speed_set(1.0, 30.0, 1.0);
  ASSERT_EQ(speeds.size(), 30u);
  for (std::size_t k = 0; k < speeds.size(); ++k) {
    EXPECT_EQ(speeds[k], 1.0 + static_cast<double>(k));
  }
}

TEST(SpeedSet, ValuesAreNotAccumulated) {
  // 1, 1.1, ..., 3: 21 values, each exactly 1 + k * 0.1 in double arithmetic; summing 0.1
  // twenty times would drift and could drop 3.0 from the set.
  const std::vector<double> speeds = make_speed_set(1.0, 3.0, 0.1);
  ASSERT_EQ(speeds.size(), 21u);
  for (std::size_t k = 0; k < speeds.size(); ++k) {
    EXPECT_EQ(speeds[k], 1.0 + static_cast<double>(k) * 0.1);
  }
  EXPECT_NEAR(speeds.back(), 3.0, 1e-12);
}

TEST(SpeedSet, StopsAtTheLastStepBelowTheMaximum) {
  // 2, 4.5, 7 (9.5 > 8).
  EXPECT_EQ(make_speed_set(2.0, 8.0, 2.5), (std::vector<double>{2.0, 4.5, 7.0}));
  EXPECT_EQ(make_speed_set(5.0, 5.0, 1.0), (std::vector<double>{5.0}));
}

TEST(SpeedSet, RejectsBadInput) {
  EXPECT_THROW(make_speed_set(1.0, 30.0, 0.0), std::invalid_argument);
  EXPECT_THROW(make_speed_set(1.0, 30.0, -1.0), std::invalid_argument);
  EXPECT_THROW(make_speed_set(30.0, 1.0, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace skylink
