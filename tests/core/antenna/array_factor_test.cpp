// Tests of the normalised vertical ULA factor of the paper (Section II-B):
//   G_A(theta) = 10 log10( sin^2(N pi (cos theta - cos theta_t) / 2)
//                          / (N^2 sin^2(pi (cos theta - cos theta_t) / 2)) )   (d = lambda/2).
#include "skylink/antenna/array_factor.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "skylink/common/units.hpp"

namespace skylink {
namespace {

// The paper's literal formula for element spacing 0.5 lambda; 0/0 at cos theta = cos theta_t.
double paper_array_factor_linear(int n, double cos_theta, double cos_tilt) {
  const double x = kPi * (cos_theta - cos_tilt) / 2.0;
  const double num = std::sin(n * x);
  const double den = n * std::sin(x);
  return (num * num) / (den * den);
}

TEST(ArrayFactor, ZeroDbExactlyAtTheSteeringAngle) {
  for (int n : {1, 2, 3, 8, 16}) {
    for (double spacing : {0.5, 0.7}) {
      for (double tilt : {0.0, 45.0, 90.0, 102.0, 180.0}) {
        EXPECT_EQ(array_factor_dB(n, spacing, tilt, tilt), 0.0)
            << n << " " << spacing << " " << tilt;
        const double c = std::cos(deg_to_rad(tilt));
        EXPECT_EQ(array_factor_linear(n, spacing, c, c), 1.0);
      }
    }
  }
}

TEST(ArrayFactor, NeverAboveZeroDb) {
  for (int n : {1, 2, 8, 16}) {
    for (double spacing : {0.5, 0.7}) {
      for (double tilt : {90.0, 96.0, 102.0, 120.0}) {
        for (double theta = 0.0; theta <= 180.0; theta += 0.01) {
          ASSERT_LE(array_factor_dB(n, spacing, theta, tilt), 0.0)
              << "N=" << n << " spacing=" << spacing << " tilt=" << tilt << " theta=" << theta;
        }
      }
    }
  }
}

TEST(ArrayFactor, OneElementIsFlat) {
  for (double theta = 0.0; theta <= 180.0; theta += 5.0) {
    EXPECT_EQ(array_factor_dB(1, 0.5, theta, 102.0), 0.0);
  }
}

TEST(ArrayFactor, SymmetricInCosThetaAboutCosTilt) {
  for (int n : {2, 5, 8, 16}) {
    for (double spacing : {0.5, 0.7}) {
      const double ct = std::cos(deg_to_rad(102.0));
      for (double delta = 0.0; delta <= 0.79; delta += 0.001) {
        const double up = array_factor_linear(n, spacing, ct + delta, ct);
        const double down = array_factor_linear(n, spacing, ct - delta, ct);
        ASSERT_NEAR(up, down, 1e-12) << "N=" << n << " delta=" << delta;
      }
    }
  }
}

TEST(ArrayFactor, EqualsThePapersFormulaForHalfWavelengthSpacing) {
  std::size_t compared = 0;
  for (int n : {2, 3, 4, 8, 16}) {
    for (double tilt : {90.0, 102.0, 110.0}) {
      const double ct = std::cos(deg_to_rad(tilt));
      for (double theta = 0.0; theta <= 180.0; theta += 0.1) {
        const double c = std::cos(deg_to_rad(theta));
        if (std::fabs(c - ct) < 1e-6) continue;  // the 0/0 point of the literal formula
        const double paper = paper_array_factor_linear(n, c, ct);
        if (paper < 1e-6) continue;  // next to a null both forms lose relative precision
        ASSERT_NEAR(array_factor_linear(n, 0.5, c, ct), paper, 1e-12 * paper)
            << "N=" << n << " tilt=" << tilt << " theta=" << theta;
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 20'000u);
}

// For d = lambda/2 the nulls sit where sin(N pi Delta / 2) = 0 and sin(pi Delta / 2) != 0:
// Delta = cos theta - cos theta_t = 2k/N, k != 0 and not a multiple of N.
TEST(ArrayFactor, NullsAtTheRightAnglesForEightElements) {
  constexpr int kN = 8;
  for (double tilt : {90.0, 102.0}) {
    const double ct = std::cos(deg_to_rad(tilt));
    int nulls = 0;
    for (int k = -kN; k <= kN; ++k) {
      if (k % kN == 0) continue;
      const double c = ct + 2.0 * k / kN;
      if (c < -1.0 || c > 1.0) continue;
      ++nulls;
      EXPECT_LT(array_factor_linear(kN, 0.5, c, ct), 1e-25) << "tilt=" << tilt << " k=" << k;
      const double theta = rad_to_deg(std::acos(c));
      EXPECT_LT(array_factor_dB(kN, 0.5, theta, tilt), -150.0) << "tilt=" << tilt << " k=" << k;
      // A null is a local minimum: 0.01 either side in Delta, x = pi k/8 +- 0.005 pi, so
      // |sin(8 x)| = sin(0.04 pi) = 0.125 and |sin x| <= 1: the factor is at least
      // (0.125 / 8)^2 = 2.4e-4 (-36 dB).
      for (double side : {-0.01, 0.01}) {
        if (c + side < -1.0 || c + side > 1.0) continue;
        EXPECT_GT(array_factor_linear(kN, 0.5, c + side, ct), 1e-5) << "k=" << k;
      }
    }
    // Delta in [-1 - ct, 1 - ct]: tilt 90 gives k = -4..4 without 0 (8 nulls); tilt 102
    // (ct = -0.2079) gives Delta in [-0.79, 1.21], k = -3..4 without 0 (7 nulls).
    EXPECT_EQ(nulls, tilt == 90.0 ? 8 : 7);
  }
}

TEST(ArrayFactor, ChebyshevPowerEqualsTheSineRatio) {
  for (int n = 1; n <= 16; ++n) {
    for (double x = 0.001; x < kPi; x += 0.001) {
      const double ratio = std::sin(n * x) / (n * std::sin(x));
      const double expected = ratio * ratio;
      if (expected < 1e-6) continue;  // nulls: relative precision is lost in both forms
      ASSERT_NEAR(normalised_chebyshev_power(n, std::cos(x)), expected, 1e-11 * expected)
          << "N=" << n << " x=" << x;
    }
  }
  // Hand values: N = 2 gives cos^2 x, N = 3 gives ((4 cos^2 x - 1) / 3)^2.
  EXPECT_DOUBLE_EQ(normalised_chebyshev_power(2, 0.5), 0.25);
  EXPECT_DOUBLE_EQ(normalised_chebyshev_power(3, 0.5), 0.0);   // (4/4 - 1) / 3 = 0
  EXPECT_DOUBLE_EQ(normalised_chebyshev_power(3, 1.0), 1.0);   // U_2(1) = 3
  EXPECT_DOUBLE_EQ(normalised_chebyshev_power(8, 1.0), 1.0);   // U_7(1) = 8
  EXPECT_DOUBLE_EQ(normalised_chebyshev_power(8, -1.0), 1.0);  // U_7(-1) = -8
}

}  // namespace
}  // namespace skylink
