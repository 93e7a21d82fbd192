// Layer-3 filter of TS 36.331 Section 5.5.3.2: F_n = (1 - a) F_{n-1} + a M_n, a = 1/2^(k/4),
// F_0 = M_1.
#include "skylink/handover/l3_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace skylink {
namespace {

TEST(L3Filter, WeightIsOneOverTwoToTheQuarterK) {
  EXPECT_EQ(l3_filter_weight(0), 1.0);  // filter off
  EXPECT_EQ(l3_filter_weight(4), 0.5);
  EXPECT_EQ(l3_filter_weight(8), 0.25);
  EXPECT_NEAR(l3_filter_weight(1), 0.8408964152537145, 1e-15);  // 2^(-1/4)
  EXPECT_NEAR(l3_filter_weight(6), 0.3535533905932738, 1e-15);  // 2^(-3/2)
}

TEST(L3Filter, FirstMeasurementIsTakenAsItIs) {
  L3Filter f(l3_filter_weight(4));
  EXPECT_FALSE(f.started());
  EXPECT_EQ(f.update(-87.5), -87.5);
  EXPECT_TRUE(f.started());
  EXPECT_EQ(f.value(), -87.5);
}

TEST(L3Filter, StepResponseFollowsTheClosedForm) {
  // M_1 = x0, then M_n = x1 for n >= 2: F_n = x1 + (x0 - x1)(1 - a)^(n - 1).
  for (const int k : {1, 4, 7}) {
    SCOPED_TRACE("k = " + std::to_string(k));
    const double a = l3_filter_weight(k);
    const double x0 = -100.0, x1 = -80.0;
    L3Filter f(a);
    f.update(x0);
    for (int n = 2; n <= 30; ++n) {
      const double expected = x1 + (x0 - x1) * std::pow(1.0 - a, n - 1);
      EXPECT_NEAR(f.update(x1), expected, 1e-12) << "n = " << n;
    }
  }
  // k = 4 by hand: -100, then -90, -85, -82.5.
  L3Filter f(l3_filter_weight(4));
  f.update(-100.0);
  EXPECT_DOUBLE_EQ(f.update(-80.0), -90.0);
  EXPECT_DOUBLE_EQ(f.update(-80.0), -85.0);
  EXPECT_DOUBLE_EQ(f.update(-80.0), -82.5);
}

TEST(L3Filter, CoefficientZeroFollowsTheInputExactly) {
  L3Filter f(l3_filter_weight(0));
  for (const double m : {-70.0, -95.25, -60.125, -60.125, -110.0, -71.3}) {
    EXPECT_EQ(f.update(m), m);
  }
}

}  // namespace
}  // namespace skylink
