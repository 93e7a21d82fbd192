// Tests of the TR 36.777 UMa-AV path loss (Table B-2) and LoS probability (Table B-1), as the
// paper writes them in Section II-B.
#include "skylink/channel/uma_av.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace skylink {
namespace {

// At h = 30 m: r1 = max(460 log10(30) - 700, 18) = max(-20.52, 18) = 18 m and
// r2 = 4300 log10(30) - 3800 = 4300 * 1.477121 - 3800 = 2551.62 m.
// P_LoS = r1/d + (1 - r1/d) exp(-d/r2):
//   d = 100:  0.18   + 0.82   * exp(-0.039191) = 0.18   + 0.82   * 0.961567 = 0.968485
//   d = 500:  0.036  + 0.964  * exp(-0.195954) = 0.036  + 0.964  * 0.822050 = 0.828456
//   d = 1000: 0.018  + 0.982  * exp(-0.391908) = 0.018  + 0.982  * 0.675767 = 0.681603
//   d = 3000: 0.006  + 0.994  * exp(-1.175724) = 0.006  + 0.994  * 0.308596 = 0.312744
TEST(UmaAvLosProbability, MatchesHandValuesAt30m) {
  EXPECT_NEAR(uma_av_los_probability(100.0, 30.0), 0.9685, 5e-5);
  EXPECT_NEAR(uma_av_los_probability(500.0, 30.0), 0.8285, 5e-5);
  EXPECT_NEAR(uma_av_los_probability(1000.0, 30.0), 0.6816, 5e-5);
  EXPECT_NEAR(uma_av_los_probability(3000.0, 30.0), 0.3127, 5e-5);
}

TEST(UmaAvLosProbability, IsOneFrom100mUp) {
  for (double h : {100.0, 120.0, 150.0, 300.0}) {
    for (double d : {0.0, 1.0, 50.0, 500.0, 5000.0, 50000.0}) {
      EXPECT_EQ(uma_av_los_probability(d, h), 1.0) << "h=" << h << " d=" << d;
    }
  }
}

TEST(UmaAvLosProbability, IsOneWithinR1) {
  // h = 30: r1 = 18 m (the floor). h = 80: r1 = 460 log10(80) - 700 = 460 * 1.90309 - 700
  // = 175.42 m. h = 99: r1 = 460 log10(99) - 700 = 460 * 1.995635 - 700 = 217.99 m.
  const std::vector<std::pair<double, double>> height_r1{
      {30.0, 18.0}, {80.0, 175.42}, {99.0, 217.99}};
  for (const auto& [h, r1] : height_r1) {
    const UmaAvCoefficients c = uma_av_coefficients(h, 2.0);
    EXPECT_NEAR(c.r1_m, r1, 0.01) << "h=" << h;
    for (double d : {0.0, 1.0, 0.5 * c.r1_m, c.r1_m}) {
      EXPECT_EQ(uma_av_los_probability(d, h), 1.0) << "h=" << h << " d=" << d;
    }
    EXPECT_LT(uma_av_los_probability(c.r1_m * 1.01, h), 1.0) << "h=" << h;
  }
}

TEST(UmaAvLosProbability, InUnitIntervalAndNonIncreasingInDistance) {
  for (double h : {22.6, 25.0, 30.0, 40.0, 50.0, 65.0, 80.0, 95.0, 99.9}) {
    double previous = 1.0;
    for (double d = 0.0; d <= 20000.0; d += 5.0) {
      const double p = uma_av_los_probability(d, h);
      ASSERT_GE(p, 0.0) << "h=" << h << " d=" << d;
      ASSERT_LE(p, 1.0) << "h=" << h << " d=" << d;
      ASSERT_LE(p, previous) << "h=" << h << " d=" << d;
      previous = p;
    }
  }
}

// 28 + 22 log10(1000) + 20 log10(2) = 28 + 66 + 6.0206 = 100.0206 dB.
TEST(UmaAvPathLoss, LosAt1kmAnd2GHz) {
  EXPECT_NEAR(uma_av_los_path_loss_dB(1000.0, 2.0), 100.0206, 1e-4);
}

// -17.5 + (46 - 7 log10 h) log10(d) + 20 log10(40 pi fc / 3); at fc = 2 GHz the constant is
// -17.5 + 20 log10(83.775804) = -17.5 + 38.462372 = 20.962372 dB.
//   h = 50,  d = 500:  slope 46 - 7 * 1.698970 = 34.107210; 20.962372 + 34.107210 * 2.698970
//                      = 20.962372 + 92.054337 = 113.016709
//   h = 30,  d = 1000: slope 46 - 7 * 1.477121 = 35.660151; 20.962372 + 35.660151 * 3
//                      = 127.942826
//   h = 200, d = 2000: slope 46 - 7 * 2.301030 = 29.892790; 20.962372 + 29.892790 * 3.301030
//                      = 20.962372 + 98.676997 = 119.639369
TEST(UmaAvPathLoss, NlosAtHandPoints) {
  EXPECT_NEAR(uma_av_nlos_path_loss_dB(500.0, 50.0, 2.0), 113.016709, 1e-5);
  EXPECT_NEAR(uma_av_nlos_path_loss_dB(1000.0, 30.0, 2.0), 127.942826, 1e-5);
  EXPECT_NEAR(uma_av_nlos_path_loss_dB(2000.0, 200.0, 2.0), 119.639369, 1e-5);
}

TEST(UmaAvPathLoss, CoefficientsReproduceTheScalarFormulas) {
  for (double h : {25.0, 60.0, 150.0}) {
    for (double fc : {0.7, 2.0, 3.5}) {
      const UmaAvCoefficients c = uma_av_coefficients(h, fc);
      for (double d : {30.0, 700.0, 4000.0}) {
        EXPECT_NEAR(c.los_offset_dB + c.los_slope * std::log10(d), uma_av_los_path_loss_dB(d, fc),
                    1e-12);
        EXPECT_NEAR(c.nlos_offset_dB + c.nlos_slope * std::log10(d),
                    uma_av_nlos_path_loss_dB(d, h, fc), 1e-12);
      }
    }
  }
}

TEST(UmaAvPathLoss, BothStrictlyIncreaseWithDistance) {
  for (double h : {23.0, 50.0, 100.0, 300.0}) {
    double los = uma_av_los_path_loss_dB(1.0, 2.0);
    double nlos = uma_av_nlos_path_loss_dB(1.0, h, 2.0);
    for (double d = 2.0; d <= 50000.0; d *= 1.1) {
      const double next_los = uma_av_los_path_loss_dB(d, 2.0);
      const double next_nlos = uma_av_nlos_path_loss_dB(d, h, 2.0);
      ASSERT_GT(next_los, los) << "d=" << d;
      ASSERT_GT(next_nlos, nlos) << "h=" << h << " d=" << d;
      los = next_los;
      nlos = next_nlos;
    }
  }
}

TEST(UmaAvPathLoss, NlosSlopeDecreasesWithHeight) {
  double previous = uma_av_coefficients(22.6, 2.0).nlos_slope;
  for (double h = 25.0; h <= 300.0; h += 5.0) {
    const double slope = uma_av_coefficients(h, 2.0).nlos_slope;
    EXPECT_LT(slope, previous) << "h=" << h;
    previous = slope;
  }
  // The slope is also what the full formula shows: PL(10 d) - PL(d).
  EXPECT_GT(
      uma_av_nlos_path_loss_dB(5000.0, 30.0, 2.0) - uma_av_nlos_path_loss_dB(500.0, 30.0, 2.0),
      uma_av_nlos_path_loss_dB(5000.0, 90.0, 2.0) - uma_av_nlos_path_loss_dB(500.0, 90.0, 2.0));
}

TEST(UmaAvCoefficients, AlwaysLosFlagFollowsHeight) {
  EXPECT_FALSE(uma_av_coefficients(99.99, 2.0).always_los);
  EXPECT_TRUE(uma_av_coefficients(100.0, 2.0).always_los);
  EXPECT_TRUE(uma_av_coefficients(300.0, 2.0).always_los);
}

}  // namespace
}  // namespace skylink
