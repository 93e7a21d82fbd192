// Tests of the Nakagami-m (Gamma power) MGFs behind the exact ergodic rate (paper Section
// II-B; docs/model.md, section 5).
#include "skylink/channel/nakagami.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace skylink {
namespace {

TEST(GammaMgf, IsOneAtZero) {
  for (double mean : {0.0, 1e-6, 1.0, 1e6}) {
    for (double m : {0.5, 1.0, 3.0, 10.0}) EXPECT_EQ(gamma_mgf(0.0, mean, m), 1.0);
  }
}

TEST(GammaMgf, MatchesTheClosedFormDirectly) {
  for (double z : {1e-3, 0.1, 1.0, 7.5, 100.0}) {
    for (double mean : {0.01, 1.0, 42.0}) {
      for (double m : {0.5, 1.0, 2.0, 3.0, 7.0}) {
        const double direct = std::pow(1.0 + z * mean / m, -m);  // (1 + z mean / m)^-m
        EXPECT_NEAR(gamma_mgf(z, mean, m), direct, 1e-14 * direct)
            << "z=" << z << " mean=" << mean << " m=" << m;
      }
    }
  }
  // A hand value: z = 1, mean = 3, m = 3 gives (1 + 1)^-3 = 0.125; m = 1 gives 1 / 4.
  EXPECT_DOUBLE_EQ(gamma_mgf(1.0, 3.0, 3.0), 0.125);
  EXPECT_DOUBLE_EQ(gamma_mgf(1.0, 3.0, 1.0), 0.25);
}

TEST(MixtureMgf, ReducesToGammaWhenAlwaysLos) {
  MixtureLink link;
  link.p_los = 1.0;
  link.mean_los = 2.5;
  link.mean_nlos = 0.1;  // must not matter
  for (double z : {0.0, 0.3, 3.0, 30.0}) {
    EXPECT_EQ(mixture_mgf(z, link), gamma_mgf(z, 2.5, link.m_los)) << "z=" << z;
  }
}

TEST(MixtureMgf, IsTheWeightedSumOfBothStates) {
  MixtureLink link{0.3, 4.0, 0.5, 3.0, 1.0};
  const double z = 0.8;
  // 0.3 (1 + 0.8 * 4 / 3)^-3 + 0.7 (1 + 0.8 * 0.5)^-1 = 0.3 / 2.0667^3 + 0.7 / 1.4
  const double expected = 0.3 * std::pow(1.0 + 0.8 * 4.0 / 3.0, -3.0) + 0.7 / 1.4;
  EXPECT_NEAR(mixture_mgf(z, link), expected, 1e-15);
  EXPECT_EQ(mixture_mgf(0.0, link), 1.0);
}

// E[exp(-z X)] by Monte Carlo: LoS with probability p (power mean_los * Gamma(m_los, 1/m_los)),
// NLoS otherwise. The exact MGF must lie within the 99.9 % confidence interval.
TEST(MixtureMgf, AgreesWithMonteCarlo) {
  const MixtureLink link{0.4, 2.0, 0.5, 3.0, 1.0};
  std::mt19937_64 rng(20240601);
  std::bernoulli_distribution los(link.p_los);
  std::gamma_distribution<double> fade_los(link.m_los, 1.0 / link.m_los);
  std::gamma_distribution<double> fade_nlos(link.m_nlos, 1.0 / link.m_nlos);
  constexpr int kDraws = 200'000;
  for (double z : {0.1, 0.7, 3.0}) {
    double sum = 0.0;
    double sum_sq = 0.0;
    for (int i = 0; i < kDraws; ++i) {
      const double x = los(rng) ? link.mean_los * fade_los(rng) : link.mean_nlos * fade_nlos(rng);
      const double v = std::exp(-z * x);
      sum += v;
      sum_sq += v * v;
    }
    const double mean = sum / kDraws;
    const double sd = std::sqrt((sum_sq / kDraws - mean * mean) / (kDraws - 1.0));
    EXPECT_NEAR(mixture_mgf(z, link), mean, 3.29 * sd) << "z=" << z;  // 99.9 % two-sided
  }
}

}  // namespace
}  // namespace skylink
