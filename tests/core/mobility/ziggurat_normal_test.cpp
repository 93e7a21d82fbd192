// The ziggurat normals (ziggurat_normal.hpp) and the Gamma variates (gamma_variate.hpp) have
// the laws they claim: moments within a few standard errors, and the fraction of draws
// beyond fixed points (including the ziggurat's tail start r) as the normal CDF gives.
#include "skylink/mobility/ziggurat_normal.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "skylink/mobility/fast_rng.hpp"
#include "skylink/mobility/gamma_variate.hpp"
#include "skylink/mobility/random.hpp"

namespace skylink {
namespace {

constexpr int kDraws = 1'000'000;

double upper_tail(double x) {
  return 0.5 * std::erfc(x / std::sqrt(2.0));
}

TEST(ZigguratNormal, LayersEndAtZeroWithEqualAreas) {
  const auto& t = ZigguratNormal::tables();
  EXPECT_DOUBLE_EQ(t.x[1], ZigguratNormal::kTailStart);
  EXPECT_EQ(t.x[ZigguratNormal::kLayers], 0.0);
  // The top layer's area x_255 (1 - f(x_255)) equals the base strip's x_0 f(r): r was chosen
  // so that the stack of equal rectangles closes at the mode.
  const double v = t.x[0] * t.f[1];
  const double top = t.x[255] * (1.0 - t.f[255]);
  EXPECT_NEAR(top / v, 1.0, 1e-9);
  for (int i = 1; i < ZigguratNormal::kLayers; ++i) EXPECT_GT(t.x[i], t.x[i + 1]);
}

TEST(ZigguratNormal, MomentsAndTailsOfTheStandardNormal) {
  Rng rng(11);
  double sum = 0.0, sum2 = 0.0, sum4 = 0.0;
  const std::vector<double> points{0.5, 1.0, 2.0, 3.0, ZigguratNormal::kTailStart, 4.0};
  std::vector<int> beyond(points.size(), 0);
  int negative = 0;
  for (int k = 0; k < kDraws; ++k) {
    const double z = rng.ziggurat_normal();
    sum += z;
    sum2 += z * z;
    sum4 += z * z * z * z;
    if (z < 0.0) ++negative;
    for (std::size_t p = 0; p < points.size(); ++p) {
      if (std::abs(z) > points[p]) ++beyond[p];
    }
  }
  const double n = kDraws;
  EXPECT_NEAR(sum / n, 0.0, 4.0 / std::sqrt(n));                   // sd of the mean: 1 / sqrt(n)
  EXPECT_NEAR(sum2 / n, 1.0, 4.0 * std::sqrt(2.0 / n));            // var of Z^2: 2
  EXPECT_NEAR(sum4 / n, 3.0, 4.0 * std::sqrt((105.0 - 9.0) / n));  // E Z^8 = 105
  EXPECT_NEAR(negative / n, 0.5, 4.0 * 0.5 / std::sqrt(n));
  for (std::size_t p = 0; p < points.size(); ++p) {
    SCOPED_TRACE("|z| > " + std::to_string(points[p]));
    const double q = 2.0 * upper_tail(points[p]);
    EXPECT_NEAR(beyond[p] / n, q, 4.0 * std::sqrt(q * (1.0 - q) / n) + 1.0 / n);
  }
}

TEST(ZigguratNormal, SameSeedSameSequence) {
  auto draws = [](std::uint64_t seed) {
    Rng rng(seed);
    std::vector<double> z(1000);
    for (double& v : z) v = rng.ziggurat_normal();
    return z;
  };
  EXPECT_EQ(draws(3), draws(3));
  EXPECT_NE(draws(3), draws(4));
}

TEST(GammaVariate, MeanAndVarianceEqualTheShape) {
  for (const double a : {1.0, 1.5, 2.5, 10.0}) {
    SCOPED_TRACE("shape " + std::to_string(a));
    Rng rng(5);
    const GammaVariate gamma(a);
    double sum = 0.0, sum2 = 0.0;
    for (int k = 0; k < kDraws; ++k) {
      const double g =
          gamma([&] { return rng.ziggurat_normal(); }, [&] { return rng.uniform01(); });
      ASSERT_GT(g, 0.0);
      sum += g;
      sum2 += g * g;
    }
    const double n = kDraws, mean = sum / n, variance = sum2 / n - mean * mean;
    // Gamma(a, 1): variance a, fourth central moment 3a^2 + 6a.
    EXPECT_NEAR(mean, a, 4.0 * std::sqrt(a / n));
    EXPECT_NEAR(variance, a, 4.0 * std::sqrt((3.0 * a * a + 6.0 * a - a * a) / n));
  }
}

TEST(GammaVariate, ExponentialTailAtShapeOne) {
  // Gamma(1) is Exp(1): P(G > 3) = e^-3.
  Rng rng(9);
  const GammaVariate gamma(1.0);
  int beyond = 0;
  for (int k = 0; k < kDraws; ++k) {
    if (gamma([&] { return rng.ziggurat_normal(); }, [&] { return rng.uniform01(); }) > 3.0) {
      ++beyond;
    }
  }
  const double q = std::exp(-3.0), n = kDraws;
  EXPECT_NEAR(beyond / n, q, 4.0 * std::sqrt(q * (1.0 - q) / n));
}

TEST(FastRng, Xoshiro256PlusPlusReferenceWords) {
  // The state splitmix64 gives seed 0 (its first four words, Vigna's reference values
  // 0xe220a8397b1dcdaf, 0x6e789e6aa1b965f4, 0x06c45d188009454f, 0xf88bb8a8724c81ec), then
  // xoshiro256++'s first word rotl(s0 + s3, 23) + s0 by hand.
  const std::uint64_t s0 = 0xe220a8397b1dcdafULL, s3 = 0xf88bb8a8724c81ecULL;
  const std::uint64_t sum = s0 + s3;
  const std::uint64_t first = ((sum << 23) | (sum >> 41)) + s0;
  FastRng rng(0);
  EXPECT_EQ(rng.next_u64(), first);
}

TEST(FastRng, UniformsAreUniform) {
  FastRng rng(21);
  std::vector<int> bins(10, 0);
  for (int k = 0; k < kDraws; ++k) {
    const double u = rng.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    ++bins[static_cast<std::size_t>(u * 10.0)];
  }
  // Chi-square with 9 degrees of freedom: 27.9 is its 0.999 quantile.
  double chi2 = 0.0;
  for (const int b : bins) chi2 += (b - kDraws / 10.0) * (b - kDraws / 10.0) / (kDraws / 10.0);
  EXPECT_LT(chi2, 27.9);
}

TEST(FastRng, ZigguratNormalsFromItHaveUnitVariance) {
  FastRng rng(8);
  double sum2 = 0.0;
  for (int k = 0; k < kDraws; ++k) {
    const double z = rng.ziggurat_normal();
    sum2 += z * z;
  }
  EXPECT_NEAR(sum2 / kDraws, 1.0, 4.0 * std::sqrt(2.0 / kDraws));
}

}  // namespace
}  // namespace skylink
