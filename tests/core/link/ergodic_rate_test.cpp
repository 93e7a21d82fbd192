// Tests of the exact ergodic spectral efficiency (link/ergodic_rate.hpp, Hamdi's lemma):
// convergence in the step, monotonicity and the Rayleigh closed form.
#include "skylink/link/ergodic_rate.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "link_test_support.hpp"
#include "skylink/link/link_model.hpp"
#include "skylink/network/hex_layout.hpp"

namespace skylink {
namespace {

// The default step 0.75 against step 0.05, whose trapezoid error exp(-pi^2 / 0.05) is far below
// double precision.
TEST(ErgodicRate, DefaultStepIsConverged) {
  const Scenario s;
  const LinkModel model(s, make_hex_layout(s.network, s.antenna));
  const ErgodicRateIntegrator fine(s.channel.nakagami_m_los, s.channel.nakagami_m_nlos, 0.05);
  ASSERT_EQ(model.rate_integrator().step(), 0.75);
  LinkWorkspace ws = model.make_workspace();
  ErgodicRateWorkspace fine_ws = fine.make_workspace(model.cell_count());
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> xy(-3000.0, 3000.0);
  double worst = 0.0;
  for (int n = 0; n < 300; ++n) {
    const double x = xy(rng);
    const double y = xy(rng);
    for (double h : {30.0, 60.0, 150.0, 300.0}) {
      model.compute_powers({x, y, h}, ws);
      const std::size_t serving = model.strongest(ws.powers);
      const double coarse = model.metrics(ws, serving).se_bps_per_Hz;
      const double reference =
          fine.spectral_efficiency(ws.powers, serving, model.noise_mW(), fine_ws);
      ASSERT_GT(reference, 0.0);
      const double relative = std::fabs(coarse - reference) / reference;
      worst = std::max(worst, relative);
      EXPECT_LT(relative, 5e-5) << "(" << x << ", " << y << ", " << h << "): " << coarse << " vs "
                                << reference;
    }
  }
  RecordProperty("worst_relative_difference", std::to_string(worst));
}

class ErgodicRateMonotonicity : public testing::TestWithParam<double> {};

// Raising one interferer's mean power lowers E[log2(1 + SINR)]; raising the serving cell's
// raises it. Both mean powers (LoS and NLoS) of the link are scaled together.
TEST_P(ErgodicRateMonotonicity, InInterferenceAndServingPower) {
  const Scenario s;
  const LinkModel model(s, make_hex_layout(s.network, s.antenna));
  LinkWorkspace ws = model.make_workspace();
  std::mt19937_64 rng(32);
  std::uniform_real_distribution<double> xy(-2500.0, 2500.0);
  for (int n = 0; n < 10; ++n) {
    model.compute_powers({xy(rng), xy(rng), GetParam()}, ws);
    const std::size_t serving = model.strongest(ws.powers);
    // The strongest interferer.
    std::size_t interferer = serving == 0 ? 1 : 0;
    for (std::size_t k = 0; k < model.cell_count(); ++k) {
      const auto i = static_cast<Eigen::Index>(k);
      if (k != serving &&
          ws.powers.mean_mW[i] > ws.powers.mean_mW[static_cast<Eigen::Index>(interferer)]) {
        interferer = k;
      }
    }
    const CellPowers base = ws.powers;
    auto se_with = [&](std::size_t cell, double factor) {
      CellPowers scaled = base;
      const auto i = static_cast<Eigen::Index>(cell);
      scaled.mean_los_mW[i] *= factor;
      scaled.mean_nlos_mW[i] *= factor;
      scaled.mean_mW[i] *= factor;
      return model.rate_integrator().spectral_efficiency(scaled, serving, model.noise_mW(),
                                                         ws.rate);
    };
    double previous_interfered = se_with(interferer, 1.0);
    double previous_served = previous_interfered;
    for (double factor : {1.5, 2.0, 4.0, 10.0, 100.0}) {
      const double interfered = se_with(interferer, factor);
      const double served = se_with(serving, factor);
      EXPECT_LT(interfered, previous_interfered) << "factor " << factor;
      EXPECT_GT(served, previous_served) << "factor " << factor;
      previous_interfered = interfered;
      previous_served = served;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Heights, ErgodicRateMonotonicity, testing::Values(30.0, 80.0, 150.0));

// e^x E1(x), computed without overflow: the power series E1(x) = -gamma - ln x
// - sum_k (-x)^k / (k k!) for x <= 1, and the continued fraction
// e^x E1(x) = 1/(x + 1 - 1/(x + 3 - 4/(x + 5 - ...))) (Numerical Recipes 6.3) beyond, evaluated
// by the modified Lentz method.
double exp_times_e1(double x) {
  if (x <= 1.0) {
    double sum = 0.0;
    double term = 1.0;
    for (int k = 1; k < 60; ++k) {
      term *= -x / k;
      sum -= term / k;
    }
    return std::exp(x) * (-std::numbers::egamma - std::log(x) + sum);
  }
  double b = x + 1.0;
  double c = 1e300;
  double d = 1.0 / b;
  double h = d;
  for (int i = 1; i < 10'000; ++i) {
    const double an = -static_cast<double>(i) * i;
    b += 2.0;
    d = 1.0 / (an * d + b);
    c = b + an / c;
    const double delta = c * d;
    h *= delta;
    if (std::fabs(delta - 1.0) < 1e-16) break;
  }
  return h;
}

TEST(ErgodicRate, ExponentialIntegralHelper) {
  EXPECT_NEAR(exp_times_e1(1.0), 0.596347362323194, 1e-14);  // e E1(1) = e * 0.2193839344
  // Against E1(x) = -Ei(-x) from std::expint where libstdc++ is accurate (it returns
  // e^-x / x, the first asymptotic term only, from x = 100 on).
  for (double x : {1e-6, 0.01, 0.5, 0.999, 1.001, 2.0, 10.0, 50.0}) {
    EXPECT_NEAR(exp_times_e1(x), -std::exp(x) * std::expint(-x), 1e-14 * exp_times_e1(x)) << x;
  }
  // Large x: e^x E1(x) = 1/x - 1/x^2 + 2/x^3 - 6/x^4 + 24/x^5 - ...; at x = 1000 that is
  // 0.001 - 1e-6 + 2e-9 - 6e-12 + 2.4e-14 = 9.99001994024e-4 (next term 1.2e-16).
  EXPECT_NEAR(exp_times_e1(1000.0), 9.99001994024e-4, 3e-16);
}

// One cell, no interferer, Rayleigh fading (m = 1), always LoS:
// E[log2(1 + snr X)], X ~ Exp(1), = e^{1/snr} E1(1/snr) / ln 2.
double rayleigh_se(double snr) {
  return exp_times_e1(1.0 / snr) / std::numbers::ln2;
}

// The integral starts where 1 - M_S(z) ~ z S = e^-18: the neglected lower tail is
// e^-18 = 1.5e-8 nats = 2.2e-8 bit/s/Hz, whatever the SNR (ergodic_rate.cpp).
constexpr double kLowerTail_bits = 2.2e-8;

double se_at_snr(const LinkModel& model, LinkWorkspace& ws, double snr) {
  model.compute_powers({300.0, 400.0, 150.0}, ws);
  const double mean_mW = snr * model.noise_mW();
  ws.powers.mean_los_mW[0] = mean_mW;
  ws.powers.mean_nlos_mW[0] = mean_mW;
  ws.powers.mean_mW[0] = mean_mW;
  return model.metrics(ws, 0).se_bps_per_Hz;
}

Scenario rayleigh_scenario(double step) {
  Scenario s;
  s.channel.nakagami_m_los = 1.0;
  s.channel.nakagami_m_nlos = 1.0;
  s.link.rate_step = step;
  return s;
}

// With step 0.5 the trapezoid error exp(-pi^2 / h) = 2.7e-9 is far below 1e-6.
TEST(ErgodicRate, RayleighSingleCellClosedFormAtStepHalf) {
  const LinkModel model(rayleigh_scenario(0.5), {test::single_cell()});
  LinkWorkspace ws = model.make_workspace();
  for (double snr_dB = -30.0; snr_dB <= 60.0; snr_dB += 2.5) {
    const double snr = std::pow(10.0, snr_dB / 10.0);
    const double closed = rayleigh_se(snr);
    EXPECT_NEAR(se_at_snr(model, ws, snr), closed, 1e-6 * closed + kLowerTail_bits)
        << "snr " << snr_dB << " dB";
  }
}

// The default step 0.75: error exp(-pi^2 / 0.75) = 1.9e-6 nats, so 1e-6 relative only where
// the rate is a few bit/s/Hz; 5e-5 relative (the convergence bound above) everywhere from
// -10 dB.
TEST(ErgodicRate, RayleighSingleCellClosedFormAtDefaultStep) {
  const LinkModel model(rayleigh_scenario(0.75), {test::single_cell()});
  LinkWorkspace ws = model.make_workspace();
  for (double snr_dB = -10.0; snr_dB <= 60.0; snr_dB += 2.5) {
    const double snr = std::pow(10.0, snr_dB / 10.0);
    const double closed = rayleigh_se(snr);
    EXPECT_NEAR(se_at_snr(model, ws, snr), closed, 5e-5 * closed) << "snr " << snr_dB << " dB";
  }
  for (double snr_dB : {20.0, 30.0, 40.0, 50.0, 60.0}) {
    const double snr = std::pow(10.0, snr_dB / 10.0);
    const double closed = rayleigh_se(snr);
    EXPECT_NEAR(se_at_snr(model, ws, snr), closed, 1e-6 * closed) << "snr " << snr_dB << " dB";
  }
}

// The same through the whole model: a UAV above 100 m at real positions around one cell.
TEST(ErgodicRate, RayleighSingleCellAtRealPositions) {
  const LinkModel model(rayleigh_scenario(0.5), {test::single_cell()});
  LinkWorkspace ws = model.make_workspace();
  for (const Position3& p : std::vector<Position3>{{300.0, 400.0, 100.0},
                                                   {-2000.0, 500.0, 150.0},
                                                   {20000.0, 5000.0, 300.0},
                                                   {60000.0, 100.0, 200.0}}) {
    model.compute_powers(p, ws);
    ASSERT_TRUE(ws.powers.all_los);
    const double snr = ws.powers.mean_los_mW[0] / model.noise_mW();
    const double closed = rayleigh_se(snr);
    EXPECT_NEAR(model.metrics(ws, 0).se_bps_per_Hz, closed, 1e-6 * closed + kLowerTail_bits)
        << "snr " << 10.0 * std::log10(snr) << " dB";
  }
}

}  // namespace
}  // namespace skylink
