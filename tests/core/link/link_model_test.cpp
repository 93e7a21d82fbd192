// Tests of LinkModel's noise and mean received powers against the paper's formula (Section
// II-B) evaluated by hand with the scalar channel and antenna functions.
#include "skylink/link/link_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "link_test_support.hpp"
#include "skylink/channel/uma_av.hpp"
#include "skylink/common/units.hpp"
#include "skylink/network/hex_layout.hpp"

namespace skylink {
namespace {

// -174 dBm/Hz + 10 log10(180e3 Hz) = -174 + 52.5527 = -121.4473 dBm over one PRB.
TEST(LinkModelNoise, OnePrbIsMinus121_45dBm) {
  const LinkModel model(Scenario{}, {test::single_cell()});
  EXPECT_NEAR(mW_to_dBm(model.noise_mW()), -121.447275, 1e-6);
  EXPECT_EQ(model.bandwidth_Hz(), 180'000.0);
  EXPECT_EQ(model.target_rate_bps(), 100'000.0);
}

TEST(LinkModelNoise, ScalesWithPrbs) {
  Scenario s;
  s.link.prb_uav = 4;  // 720 kHz: -174 + 10 log10(720e3) = -174 + 58.5733 = -115.4267 dBm
  const LinkModel model(s, {test::single_cell()});
  EXPECT_NEAR(mW_to_dBm(model.noise_mW()), -115.426675, 1e-6);
  EXPECT_EQ(model.bandwidth_Hz(), 720'000.0);
}

// UAV positions around the single cell: in front of, beside and behind the sector, near and
// far, below and above 100 m.
const std::vector<Position3> kPoints{
    {300.0, 400.0, 60.0},    {-250.0, 130.0, 35.0}, {1200.0, -800.0, 90.0}, {50.0, 20.0, 150.0},
    {-2000.0, -10.0, 300.0}, {0.5, 3000.0, 23.0},   {-40.0, -70.0, 99.0},   {700.0, 404.0, 100.0},
    {5.0, -3.0, 26.0},       {0.0, 0.0, 50.0},      {0.0, 0.0, 150.0}};

TEST(LinkModelPowers, SingleCellMatchesTheHandFormula) {
  const Scenario s;
  const Cell cell = test::single_cell();
  const LinkModel model(s, {cell});
  LinkWorkspace ws = model.make_workspace();
  for (const Position3& p : kPoints) {
    model.compute_powers(p, ws);
    const test::HandLink hand = test::hand_link(s, cell, p);
    SCOPED_TRACE(testing::Message()
                 << "p = (" << p.x_m << ", " << p.y_m << ", " << p.z_m
                 << "), theta = " << hand.theta_deg << ", phi = " << hand.phi_deg);
    EXPECT_NEAR(mW_to_dBm(ws.powers.mean_los_mW[0]), hand.los_dBm, 1e-9);
    EXPECT_NEAR(ws.powers.los_probability[0], hand.p_los, 1e-12);
    if (hand.p_los < 1.0) {
      EXPECT_NEAR(mW_to_dBm(ws.powers.mean_nlos_mW[0]), hand.nlos_dBm, 1e-9);
    }
    EXPECT_NEAR(mW_to_dBm(ws.powers.mean_mW[0]), mW_to_dBm(hand.mean_mW), 1e-9);
    EXPECT_EQ(ws.powers.all_los, hand.p_los >= 1.0);
  }
}

// One point worked through by hand: p = (300, 400, 60) from the mast at (0, 0, 25).
//   d2D = 500, dz = 35, d3D = sqrt(250000 + 1225) = 501.2235 m
//   theta = atan2(500, 35) = 85.9958 deg; phi = atan2(400, 300) - 30 = 53.1301 - 30 = 23.1301
//   A_E,V = -12 (4.0042 / 65)^2 = -0.045539; A_E,H = -12 (23.1301 / 65)^2 = -1.519531
//   G_E = 8 - 0.045539 - 1.519531 = 6.434930 dBi
//   G_A: Delta = cos(85.9958) - cos(102) = 0.069829 + 0.207912 = 0.277741,
//        x = pi Delta / 2 = 0.436274; sin(8x)^2 / (64 sin(x)^2) = 0.116679 / 11.427950
//        = 0.0102100 -> -19.9097 dB
//   PL_LoS = 28 + 22 log10(501.2235) + 6.0206 = 28 + 59.4007 + 6.0206 = 93.4213 dB
//   P_LoS = 10 log10(1/50) + 46 + 6.4349 - 19.9097 - 93.4213
//         = -16.9897 + 46 + 6.4349 - 19.9097 - 93.4213 = -77.8858 dBm
TEST(LinkModelPowers, OneWorkedPoint) {
  const LinkModel model(Scenario{}, {test::single_cell()});
  LinkWorkspace ws = model.make_workspace();
  model.compute_powers({300.0, 400.0, 60.0}, ws);
  EXPECT_NEAR(mW_to_dBm(ws.powers.mean_los_mW[0]), -77.8858, 2e-4);
}

TEST(LinkModelPowers, ArrayGainAddsTenLog10N) {
  Scenario with_gain;
  with_gain.antenna.array_gain = true;
  const Scenario without_gain;
  for (int n : {1, 4, 8}) {
    with_gain.antenna.elements = n;
    Scenario plain = without_gain;
    plain.antenna.elements = n;
    const LinkModel a(with_gain, {test::single_cell()});
    const LinkModel b(plain, {test::single_cell()});
    LinkWorkspace wa = a.make_workspace();
    LinkWorkspace wb = b.make_workspace();
    for (const Position3& p : kPoints) {
      a.compute_powers(p, wa);
      b.compute_powers(p, wb);
      const double expected_dB = 10.0 * std::log10(n);  // 0, 6.0206, 9.0309 dB
      EXPECT_NEAR(mW_to_dBm(wa.powers.mean_los_mW[0]) - mW_to_dBm(wb.powers.mean_los_mW[0]),
                  expected_dB, 1e-10);
      EXPECT_NEAR(mW_to_dBm(wa.powers.mean_mW[0]) - mW_to_dBm(wb.powers.mean_mW[0]), expected_dB,
                  1e-10);
      EXPECT_NEAR(mW_to_dBm(wa.powers.mean_los_mW[0]),
                  test::hand_link(with_gain, test::single_cell(), p).los_dBm, 1e-9);
    }
  }
}

// The three sectors of a site see the UAV over the same distance: the path loss each implies,
// (10 log10(n_u/n_t) + P_b + G_E + G_A) - P, is the same for all three and equals the formula.
TEST(LinkModelPowers, CoLocatedSectorsShareThePathLoss) {
  const Scenario s;
  Cells cells;
  for (double azimuth : {30.0, 150.0, 270.0}) {
    Cell c = test::single_cell();
    c.cell_id = static_cast<int>(cells.size());
    c.azimuth_deg = azimuth;
    c.tilt_deg = 100.0 + static_cast<double>(cells.size()) * 3.0;  // tilts differ too
    c.tx_power_dBm = 43.0 + static_cast<double>(cells.size());
    cells.push_back(c);
  }
  const LinkModel model(s, cells);
  LinkWorkspace ws = model.make_workspace();
  for (const Position3& p : kPoints) {
    model.compute_powers(p, ws);
    const double d3d = std::hypot(p.x_m, p.y_m, p.z_m - 25.0);
    const double los_pl_dB =
        test::hand_link(s, cells[0], p).budget_dBm - mW_to_dBm(ws.powers.mean_los_mW[0]);
    const double nlos_pl_dB =
        test::hand_link(s, cells[0], p).budget_dBm - mW_to_dBm(ws.powers.mean_nlos_mW[0]);
    EXPECT_NEAR(los_pl_dB, uma_av_los_path_loss_dB(d3d, 2.0), 1e-9);
    if (ws.powers.los_probability[0] < 1.0) {
      EXPECT_NEAR(nlos_pl_dB, uma_av_nlos_path_loss_dB(d3d, p.z_m, 2.0), 1e-9);
    }
    for (std::size_t k = 1; k < cells.size(); ++k) {
      const auto i = static_cast<Eigen::Index>(k);
      const double budget_dBm = test::hand_link(s, cells[k], p).budget_dBm;
      EXPECT_NEAR(budget_dBm - mW_to_dBm(ws.powers.mean_los_mW[i]), los_pl_dB, 1e-9);
      EXPECT_NEAR(budget_dBm - mW_to_dBm(ws.powers.mean_nlos_mW[i]), nlos_pl_dB, 1e-9);
      EXPECT_EQ(ws.powers.los_probability[i], ws.powers.los_probability[0]);
    }
  }
}

TEST(LinkModelPowers, HexNetworkMatchesTheHandFormulaEverywhere) {
  const Scenario s;
  const Cells cells = make_hex_layout(s.network, s.antenna);
  const LinkModel model(s, cells);
  LinkWorkspace ws = model.make_workspace();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> xy(-3000.0, 3000.0);
  std::uniform_real_distribution<double> height(22.6, 300.0);
  for (int n = 0; n < 50; ++n) {
    const Position3 p{xy(rng), xy(rng), height(rng)};
    model.compute_powers(p, ws);
    for (std::size_t k = 0; k < cells.size(); ++k) {
      const test::HandLink hand = test::hand_link(s, cells[k], p);
      ASSERT_NEAR(mW_to_dBm(ws.powers.mean_mW[static_cast<Eigen::Index>(k)]),
                  mW_to_dBm(hand.mean_mW), 1e-9)
          << "cell " << k << " at (" << p.x_m << ", " << p.y_m << ", " << p.z_m << ")";
    }
  }
}

TEST(LinkModelStrongest, PicksTheLargestMeanPower) {
  const Scenario s;
  const LinkModel model(s, make_hex_layout(s.network, s.antenna));
  LinkWorkspace ws = model.make_workspace();
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> xy(-3000.0, 3000.0);
  std::uniform_real_distribution<double> height(22.6, 300.0);
  for (int n = 0; n < 200; ++n) {
    model.compute_powers({xy(rng), xy(rng), height(rng)}, ws);
    std::size_t best = 0;
    for (std::size_t k = 1; k < model.cell_count(); ++k) {
      if (ws.powers.mean_mW[static_cast<Eigen::Index>(k)] >
          ws.powers.mean_mW[static_cast<Eigen::Index>(best)]) {
        best = k;
      }
    }
    ASSERT_EQ(model.strongest(ws.powers), best);
  }
}

TEST(LinkModelStrongest, TiesGoToTheLowestIndex) {
  const Cell c = test::single_cell();
  const LinkModel model(Scenario{}, {c, c, c});
  LinkWorkspace ws = model.make_workspace();
  model.compute_powers({400.0, 300.0, 80.0}, ws);
  ASSERT_EQ(ws.powers.mean_mW[0], ws.powers.mean_mW[2]);
  EXPECT_EQ(model.strongest(ws.powers), 0u);
}

}  // namespace
}  // namespace skylink
