// Tests of the vectorised cos and atan2 (common/vector_math.hpp) against libm: the header
// promises 1e-15 absolute for finite inputs.
#include "skylink/common/vector_math.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace skylink {
namespace {

constexpr double kTolerance = 1e-15;
constexpr std::size_t kDraws = 100'000;

std::vector<double> uniform_draws(std::mt19937_64& rng, double lo, double hi, std::size_t n) {
  std::uniform_real_distribution<double> u(lo, hi);
  std::vector<double> x(n);
  for (double& v : x) v = u(rng);
  return x;
}

void expect_cos_matches_libm(const std::vector<double>& x, const char* label) {
  std::vector<double> out(x.size());
  vector_cos(x.data(), out.data(), x.size());
  std::size_t bad = 0;
  double worst = 0.0;
  double worst_x = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double error = std::fabs(out[i] - std::cos(x[i]));
    if (error > kTolerance) ++bad;
    if (error > worst) {
      worst = error;
      worst_x = x[i];
    }
  }
  EXPECT_EQ(bad, 0u) << label << ": worst error " << worst << " at x = " << worst_x;
}

// |x| < 2^20 * 2 pi = 6.6e6 is the range the header's range reduction is written for.
TEST(VectorCos, MatchesLibmOverWideRanges) {
  std::mt19937_64 rng(11);
  expect_cos_matches_libm(uniform_draws(rng, -std::numbers::pi, std::numbers::pi, kDraws),
                          "[-pi, pi]");
  expect_cos_matches_libm(uniform_draws(rng, -100.0, 100.0, kDraws), "[-100, 100]");
  expect_cos_matches_libm(uniform_draws(rng, -1e4, 1e4, kDraws), "[-1e4, 1e4]");
  expect_cos_matches_libm(uniform_draws(rng, -6e6, 6e6, kDraws), "[-6e6, 6e6]");
}

TEST(VectorCos, MatchesLibmAtQuadrantBoundaries) {
  std::vector<double> x{0.0, -0.0, 1e-300, -1e-300, 1e-8};
  for (int k = -400; k <= 400; ++k) {
    const double b = k * (std::numbers::pi / 2.0);
    x.insert(x.end(), {b, std::nextafter(b, 1e9), std::nextafter(b, -1e9)});
  }
  expect_cos_matches_libm(x, "k pi / 2");
  double one = 0.0;
  vector_cos(&one, &one, 1);
  EXPECT_EQ(one, 1.0);  // cos(0) = 1 exactly
}

TEST(VectorCos, OutputMayAliasInput) {
  std::vector<double> x{0.5, 1.5, -2.5, 100.0};
  const std::vector<double> copy = x;
  vector_cos(x.data(), x.data(), x.size());
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(x[i], std::cos(copy[i]), kTolerance);
}

void expect_atan2_matches_libm(const std::vector<double>& y, const std::vector<double>& x,
                               const char* label) {
  std::vector<double> out(x.size());
  vector_atan2(y.data(), x.data(), out.data(), x.size());
  std::size_t bad = 0;
  double worst = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double error = std::fabs(out[i] - std::atan2(y[i], x[i]));
    if (error > kTolerance) ++bad;
    worst = std::max(worst, error);
  }
  EXPECT_EQ(bad, 0u) << label << ": worst error " << worst;
}

TEST(VectorAtan2, MatchesLibmOverWideRanges) {
  std::mt19937_64 rng(12);
  for (double scale : {1e-300, 1e-6, 1.0, 3e3, 1e8, 1e300}) {
    expect_atan2_matches_libm(uniform_draws(rng, -scale, scale, kDraws),
                              uniform_draws(rng, -scale, scale, kDraws), "uniform square");
  }
  // Mixed magnitudes: ratios from 1e-12 to 1e12, the far ends of each octant.
  std::vector<double> y = uniform_draws(rng, -1.0, 1.0, kDraws);
  std::vector<double> x = uniform_draws(rng, -1.0, 1.0, kDraws);
  const std::vector<double> e = uniform_draws(rng, -12.0, 12.0, kDraws);
  for (std::size_t i = 0; i < kDraws; ++i) y[i] *= std::pow(10.0, e[i]);
  expect_atan2_matches_libm(y, x, "mixed magnitudes");
}

TEST(VectorAtan2, MatchesLibmAtQuadrantAndOctantBoundaries) {
  std::vector<double> y;
  std::vector<double> x;
  for (double r : {1e-200, 0.5, 1.0, 7.0, 1e200}) {
    // The axes and the diagonals, and one ulp either side of each diagonal.
    for (auto [a, b] : std::vector<std::pair<double, double>>{{0.0, 1.0},
                                                              {1.0, 0.0},
                                                              {0.0, -1.0},
                                                              {-1.0, 0.0},
                                                              {1.0, 1.0},
                                                              {1.0, -1.0},
                                                              {-1.0, 1.0},
                                                              {-1.0, -1.0}}) {
      y.push_back(a * r);
      x.push_back(b * r);
    }
    for (double s : {1.0, -1.0}) {
      for (double t : {1.0, -1.0}) {
        y.push_back(s * std::nextafter(r, 0.0));
        x.push_back(t * r);
        y.push_back(s * std::nextafter(r, 1e300));
        x.push_back(t * r);
      }
    }
    // tan(pi/12) = 0.2679..., where the argument shift switches on.
    y.push_back(0.26794919243112270647 * r);
    x.push_back(r);
  }
  expect_atan2_matches_libm(y, x, "boundaries");
}

TEST(VectorAtan2, DocumentedConventionsAtTheOrigin) {
  const double y[] = {0.0, 0.0, 1.0, -1.0};
  const double x[] = {0.0, -1.0, 0.0, 0.0};
  double out[4];
  vector_atan2(y, x, out, 4);
  EXPECT_EQ(out[0], 0.0);                        // atan2(0, 0) = 0
  EXPECT_NEAR(out[1], std::numbers::pi, 1e-15);  // on the negative x axis: +pi
  EXPECT_NEAR(out[2], std::numbers::pi / 2, 1e-15);
  EXPECT_NEAR(out[3], -std::numbers::pi / 2, 1e-15);
}

}  // namespace
}  // namespace skylink
