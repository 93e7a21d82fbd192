// Tests of the unit helpers (common/units.hpp).
#include "skylink/common/units.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace skylink {
namespace {

TEST(Units, DbAndLinear) {
  EXPECT_DOUBLE_EQ(db_to_linear(0.0), 1.0);
  EXPECT_DOUBLE_EQ(db_to_linear(10.0), 10.0);
  EXPECT_DOUBLE_EQ(db_to_linear(-30.0), 1e-3);
  EXPECT_NEAR(db_to_linear(3.0), 1.99526231496888, 1e-14);  // 10^0.3
  EXPECT_DOUBLE_EQ(linear_to_db(100.0), 20.0);
  EXPECT_NEAR(linear_to_db(2.0), 3.01029995663981, 1e-14);          // 10 log10 2
  EXPECT_NEAR(linear_to_db(1.0 / 50.0), -16.9897000433602, 1e-13);  // 10 log10(1/50)
  for (double x : {-174.0, -121.447, 0.0, 46.0}) {
    EXPECT_NEAR(linear_to_db(db_to_linear(x)), x, 1e-12);
    EXPECT_NEAR(mW_to_dBm(dBm_to_mW(x)), x, 1e-12);
  }
  EXPECT_DOUBLE_EQ(dBm_to_mW(46.0), std::pow(10.0, 4.6));  // 46 dBm = 39.8 W
}

TEST(Units, Angles) {
  EXPECT_DOUBLE_EQ(deg_to_rad(180.0), kPi);
  EXPECT_DOUBLE_EQ(rad_to_deg(kPi / 2.0), 90.0);
  EXPECT_DOUBLE_EQ(rad_to_deg(deg_to_rad(102.0)), 102.0);
}

TEST(Units, WrapDegIsInHalfOpenRange) {
  EXPECT_EQ(wrap_deg(0.0), 0.0);
  EXPECT_EQ(wrap_deg(180.0), 180.0);
  EXPECT_EQ(wrap_deg(-180.0), 180.0);  // (-180, 180]: -180 maps to 180
  EXPECT_EQ(wrap_deg(540.0), 180.0);
  EXPECT_EQ(wrap_deg(-540.0), 180.0);
  EXPECT_DOUBLE_EQ(wrap_deg(190.0), -170.0);
  EXPECT_DOUBLE_EQ(wrap_deg(-190.0), 170.0);
  EXPECT_DOUBLE_EQ(wrap_deg(270.0), -90.0);
  EXPECT_DOUBLE_EQ(wrap_deg(725.0), 5.0);
  for (double a = -2000.0; a <= 2000.0; a += 0.37) {
    const double w = wrap_deg(a);
    ASSERT_GT(w, -180.0) << a;
    ASSERT_LE(w, 180.0) << a;
    const double turns = (a - w) / 360.0;  // a whole number of turns away
    ASSERT_NEAR(turns, std::round(turns), 1e-9) << a;
  }
}

}  // namespace
}  // namespace skylink
