// Nakagami-m fading in time (fading_process.hpp): Omega = (1/2m) sum of 2m squared AR(1)
// Gaussians is Gamma(m, 1/m) at every step, mean 1 and variance 1/m, and its lag-one
// correlation is rho^2 when each Gaussian's is rho (corr(X_n^2, X_{n+1}^2) = rho^2 for
// jointly Gaussian X of correlation rho); rho is Clarke's J0(2 pi f_D dt).
#include "skylink/handover/fading_process.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace skylink {
namespace {

constexpr double kSpeedOfLight_mps = 299'792'458.0;
constexpr int kSteps = 200'000;

struct GainStats {
  double mean = 0.0;
  double variance = 0.0;
  double lag1_correlation = 0.0;
};

GainStats run(double m, double rho, std::uint64_t seed) {
  FastRng rng(seed);
  NakagamiProcess fading;
  fading.reset(m, rng);
  std::vector<double> g(kSteps);
  for (double& v : g) v = fading.step(rho, rng);
  GainStats s;
  for (const double v : g) s.mean += v;
  s.mean /= kSteps;
  double lag1 = 0.0;
  for (std::size_t k = 0; k < g.size(); ++k) {
    s.variance += (g[k] - s.mean) * (g[k] - s.mean);
    if (k + 1 < g.size()) lag1 += (g[k] - s.mean) * (g[k + 1] - s.mean);
  }
  s.lag1_correlation = lag1 / s.variance;
  s.variance /= kSteps - 1;
  return s;
}

// Mean 1 and variance 1/m within 4 standard errors. For Gamma(m, 1/m) the sample variance
// has standard error sqrt((mu_4 - sigma^4) / n) with mu_4 = (3 + 6/m) / m^2 (excess kurtosis
// 6/m). Correlated steps count as n = N (1 - phi) / (1 + phi) independent ones, phi = rho^2
// the gain's lag-one correlation (the variance of the mean of a series with correlations
// phi^k); the squared deviations decorrelate at least as fast.
void expect_gamma_marginal(double m, double rho) {
  SCOPED_TRACE("m = " + std::to_string(m) + ", rho = " + std::to_string(rho));
  const GainStats s = run(m, rho, 42);
  const double phi = rho * rho;
  const double n = kSteps * (1.0 - phi) / (1.0 + phi);
  const double sigma2 = 1.0 / m;
  const double mu4 = (3.0 + 6.0 / m) / (m * m);
  EXPECT_NEAR(s.mean, 1.0, 4.0 * std::sqrt(sigma2 / n));
  EXPECT_NEAR(s.variance, sigma2, 4.0 * std::sqrt((mu4 - sigma2 * sigma2) / n));
}

TEST(NakagamiProcess, ComponentsAreTwiceTheShape) {
  FastRng rng(1);
  NakagamiProcess fading;
  fading.reset(0.5, rng);
  EXPECT_EQ(fading.components(), 1);
  fading.reset(1.0, rng);
  EXPECT_EQ(fading.components(), 2);
  fading.reset(3.0, rng);
  EXPECT_EQ(fading.components(), 6);
}

TEST(NakagamiProcess, IndependentStepsHaveMeanOneAndVarianceOneOverM) {
  for (const double m : {1.0, 3.0, 0.5}) expect_gamma_marginal(m, 0.0);
}

TEST(NakagamiProcess, CorrelatedStepsKeepTheGammaMarginal) {
  for (const double m : {1.0, 3.0, 0.5}) expect_gamma_marginal(m, 0.9);
}

TEST(NakagamiProcess, GainLagOneCorrelationIsRhoSquared) {
  // The sample autocorrelation of 2e5 steps has a standard error near sqrt((1 - phi^2) / N)
  // < 0.0023 here; 0.01 leaves room for the gain's heavy tail at m = 0.5.
  for (const double m : {1.0, 3.0, 0.5}) {
    for (const double rho : {0.5, 0.9, 0.99}) {
      SCOPED_TRACE("m = " + std::to_string(m) + ", rho = " + std::to_string(rho));
      EXPECT_NEAR(run(m, rho, 7).lag1_correlation, rho * rho, 0.01);
    }
  }
}

TEST(NakagamiProcess, SameSeedSameSequence) {
  auto sequence = [](std::uint64_t seed) {
    FastRng rng(seed);
    NakagamiProcess fading;
    fading.reset(3.0, rng);
    std::vector<double> g{fading.gain()};
    for (int k = 0; k < 1000; ++k) g.push_back(fading.step(0.8, rng));
    return g;
  };
  EXPECT_EQ(sequence(5), sequence(5));
  EXPECT_NE(sequence(5), sequence(6));
}

TEST(ClarkeCorrelation, OneAtRest) {
  EXPECT_EQ(clarke_correlation(0.0, 2.0, 0.04), 1.0);
}

TEST(ClarkeCorrelation, BesselJ0OfTwoPiDopplerTimesStep) {
  // 2 pi f_D dt = x with f_D = v f_c / c: v = x c / (2 pi f_c dt).
  const double carrier_GHz = 2.0, dt_s = 0.04;
  auto speed_for = [&](double x) {
    return x * kSpeedOfLight_mps / (2.0 * std::numbers::pi * carrier_GHz * 1e9 * dt_s);
  };
  // The first zero of J0 (Abramowitz and Stegun Table 9.5): 2.404825557695773; v = 1.434 m/s.
  EXPECT_NEAR(clarke_correlation(speed_for(2.404825557695773), carrier_GHz, dt_s), 0.0, 1e-7);
  // J0(1) = 0.7651976865579666 (Abramowitz and Stegun Table 9.1).
  EXPECT_NEAR(clarke_correlation(speed_for(1.0), carrier_GHz, dt_s), 0.7651976865579666, 1e-7);
  // The argument scales with speed, carrier and step alike.
  EXPECT_DOUBLE_EQ(clarke_correlation(2.0, 2.0, 0.04), clarke_correlation(1.0, 4.0, 0.04));
  EXPECT_DOUBLE_EQ(clarke_correlation(2.0, 2.0, 0.04), clarke_correlation(1.0, 2.0, 0.08));
}

TEST(BesselJ0, WithinTheTablesErrorOfTheStandardLibrary) {
  // Abramowitz and Stegun 9.4.1 / 9.4.3 bound the error by 5e-8 and ~1e-7; 30 m/s at 2 GHz
  // and 40 ms is x = 50.3, so [0, 200] covers every speed the scenario allows.
  double worst = 0.0;
  for (double x = 0.0; x <= 200.0; x += 0.001) {
    worst = std::max(worst, std::abs(bessel_j0(x) - std::cyl_bessel_j(0.0, x)));
  }
  EXPECT_LT(worst, 1e-7);
  EXPECT_EQ(bessel_j0(-2.0), bessel_j0(2.0));
}

}  // namespace
}  // namespace skylink
