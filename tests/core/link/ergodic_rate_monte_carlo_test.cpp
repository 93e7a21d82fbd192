// The exact ergodic spectral efficiency against an independent Monte Carlo estimate: the LoS
// state of every link drawn with its TR 36.777 probability, Gamma(m, 1/m) fading per link.
#include <gtest/gtest.h>

#include <cmath>

#include "link_test_support.hpp"
#include "skylink/link/link_model.hpp"
#include "skylink/network/hex_layout.hpp"

namespace skylink {
namespace {

struct MonteCarloCase {
  Position3 p;
  bool all_los;  // h >= 100 m
};

class ErgodicRateMonteCarlo : public testing::TestWithParam<MonteCarloCase> {};

TEST_P(ErgodicRateMonteCarlo, ExactRateLiesInThe99PercentInterval) {
  const Scenario s;
  const LinkModel model(s, make_hex_layout(s.network, s.antenna));
  LinkWorkspace ws = model.make_workspace();
  const MonteCarloCase& c = GetParam();
  const LinkMetrics m = model.evaluate(c.p, ws);
  ASSERT_EQ(ws.powers.all_los, c.all_los);
  const test::MonteCarloEstimate mc = test::monte_carlo_spectral_efficiency(
      ws.powers, m.serving, model.noise_mW(), s.channel.nakagami_m_los, s.channel.nakagami_m_nlos,
      200'000, 20240607);
  // 99 % two-sided: 2.576 standard errors. Seven cases at 99 % each leave a 7 % chance that a
  // given seed puts one of them outside by chance; a one-off run with 2e6 draws put every
  // case within one standard error of the exact value.
  EXPECT_NEAR(m.se_bps_per_Hz, mc.mean, 2.576 * mc.standard_error)
      << "exact " << m.se_bps_per_Hz << ", Monte Carlo " << mc.mean << " +- " << mc.standard_error
      << ", mean SINR " << m.sinr_dB << " dB";
}

INSTANTIATE_TEST_SUITE_P(LosOnlyAndMixed, ErgodicRateMonteCarlo,
                         testing::Values(MonteCarloCase{{123.0, -456.0, 150.0}, true},
                                         MonteCarloCase{{-1500.0, 800.0, 300.0}, true},
                                         MonteCarloCase{{2100.0, 2400.0, 150.0}, true},
                                         MonteCarloCase{{200.0, 350.0, 30.0}, false},
                                         MonteCarloCase{{-600.0, -420.0, 50.0}, false},
                                         MonteCarloCase{{1100.0, 90.0, 80.0}, false},
                                         MonteCarloCase{{-2300.0, 1700.0, 40.0}, false}));

}  // namespace
}  // namespace skylink
