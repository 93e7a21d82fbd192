// Tests of LinkModel's metrics: mean SINR S / (N + sum I) (paper Section II-C), the
// disconnection rule rate < r_t, and determinism.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <random>
#include <vector>

#include "skylink/common/units.hpp"
#include "skylink/link/link_model.hpp"
#include "skylink/network/hex_layout.hpp"

namespace skylink {
namespace {

std::vector<Position3> random_positions(std::uint64_t seed, int count) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> xy(-3000.0, 3000.0);
  std::uniform_real_distribution<double> height(22.6, 300.0);
  std::vector<Position3> points;
  for (int n = 0; n < count; ++n) points.push_back({xy(rng), xy(rng), height(rng)});
  return points;
}

class LinkMetricsTest : public testing::Test {
 protected:
  Scenario scenario_;
  LinkModel model_{scenario_, make_hex_layout(scenario_.network, scenario_.antenna)};
};

TEST_F(LinkMetricsTest, MeanSinrIsSignalOverNoisePlusInterference) {
  LinkWorkspace ws = model_.make_workspace();
  for (const Position3& p : random_positions(21, 100)) {
    model_.compute_powers(p, ws);
    for (std::size_t serving : {model_.strongest(ws.powers), std::size_t{0}, std::size_t{77}}) {
      double interference_mW = 0.0;
      for (std::size_t k = 0; k < model_.cell_count(); ++k) {
        if (k != serving) interference_mW += ws.powers.mean_mW[static_cast<Eigen::Index>(k)];
      }
      const double signal_mW = ws.powers.mean_mW[static_cast<Eigen::Index>(serving)];
      const LinkMetrics m = model_.mean_metrics(ws.powers, serving);
      EXPECT_EQ(m.serving, serving);
      EXPECT_EQ(m.serving_cell_id, model_.cells()[serving].cell_id);
      EXPECT_NEAR(m.rx_dBm, 10.0 * std::log10(signal_mW), 1e-12);
      EXPECT_NEAR(m.sinr_dB, 10.0 * std::log10(signal_mW / (model_.noise_mW() + interference_mW)),
                  1e-9);
    }
  }
}

TEST_F(LinkMetricsTest, EvaluateServesTheStrongestCell) {
  LinkWorkspace ws = model_.make_workspace();
  for (const Position3& p : random_positions(22, 50)) {
    const LinkMetrics m = model_.evaluate(p, ws);
    EXPECT_EQ(m.serving, model_.strongest(ws.powers));
    const LinkMetrics again = model_.metrics(ws, m.serving);
    EXPECT_EQ(m.se_bps_per_Hz, again.se_bps_per_Hz);
    EXPECT_EQ(m.rate_bps, model_.bandwidth_Hz() * m.se_bps_per_Hz);
  }
}

TEST_F(LinkMetricsTest, DisconnectedIffRateBelowTarget) {
  LinkWorkspace ws = model_.make_workspace();
  int disconnected = 0;
  int connected = 0;
  for (const Position3& p : random_positions(23, 400)) {
    const LinkMetrics m = model_.evaluate(p, ws);
    EXPECT_EQ(m.disconnected, m.rate_bps < model_.target_rate_bps());
    (m.disconnected ? disconnected : connected) += 1;
  }
  // Both outcomes occur at the paper's settings (r_t = 100 kbit/s over 180 kHz).
  EXPECT_GT(disconnected, 0);
  EXPECT_GT(connected, 0);
}

TEST_F(LinkMetricsTest, DisconnectionFollowsTheTarget) {
  LinkWorkspace ws = model_.make_workspace();
  Scenario strict = scenario_;
  strict.link.target_rate_bps = 1e12;  // unreachable over 180 kHz
  Scenario lax = scenario_;
  lax.link.target_rate_bps = 0.0;
  const LinkModel strict_model(strict, model_.cells());
  const LinkModel lax_model(lax, model_.cells());
  for (const Position3& p : random_positions(24, 20)) {
    EXPECT_TRUE(strict_model.evaluate(p, ws).disconnected);
    EXPECT_FALSE(lax_model.evaluate(p, ws).disconnected);
  }
}

void expect_bit_identical(const LinkMetrics& a, const LinkMetrics& b) {
  auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  EXPECT_EQ(a.serving, b.serving);
  EXPECT_EQ(a.serving_cell_id, b.serving_cell_id);
  EXPECT_EQ(bits(a.rx_dBm), bits(b.rx_dBm));
  EXPECT_EQ(bits(a.sinr_dB), bits(b.sinr_dB));
  EXPECT_EQ(bits(a.se_bps_per_Hz), bits(b.se_bps_per_Hz));
  EXPECT_EQ(bits(a.rate_bps), bits(b.rate_bps));
  EXPECT_EQ(a.disconnected, b.disconnected);
}

TEST_F(LinkMetricsTest, BitIdenticalAcrossCallsAndInstances) {
  const LinkModel other(scenario_, make_hex_layout(scenario_.network, scenario_.antenna));
  LinkWorkspace ws = model_.make_workspace();
  LinkWorkspace other_ws = other.make_workspace();
  const std::vector<Position3> points = random_positions(25, 100);
  std::vector<LinkMetrics> first;
  for (const Position3& p : points) first.push_back(model_.evaluate(p, ws));
  // Second pass in reverse order, so each workspace last held a different position.
  for (std::size_t n = points.size(); n-- > 0;) {
    expect_bit_identical(model_.evaluate(points[n], ws), first[n]);
    expect_bit_identical(other.evaluate(points[n], other_ws), first[n]);
  }
}

}  // namespace
}  // namespace skylink
