// Tests of the paper's hexagonal network (Section II-A; Table I: 6 km x 6 km, ISD 1 km).
#include "skylink/network/hex_layout.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace skylink {
namespace {

Cells default_layout() {
  return make_hex_layout(NetworkConfig{}, AntennaConfig{});
}

// Sites by site_id: (x, y).
std::map<int, std::pair<double, double>> sites_of(const Cells& cells) {
  std::map<int, std::pair<double, double>> sites;
  for (const Cell& c : cells) sites.emplace(c.site_id, std::make_pair(c.x_m, c.y_m));
  return sites;
}

// Rows are ISD sqrt(3)/2 = 866.03 m apart; |y| <= 3000 keeps rows -3..3. Even rows hold
// x = -3000, -2000, ..., 3000 (7 sites), odd rows x = -2500, ..., 2500 (6 sites):
// 3 * 7 + 4 * 6 = 45 sites, 3 sectors each = 135 cells.
TEST(HexLayout, PaperDefaultHas45SitesAnd135Cells) {
  const Cells cells = default_layout();
  EXPECT_EQ(cells.size(), 135u);
  EXPECT_EQ(sites_of(cells).size(), 45u);
  std::set<std::pair<double, double>> positions;
  for (const Cell& c : cells) positions.insert({c.x_m, c.y_m});
  EXPECT_EQ(positions.size(), 45u);
}

TEST(HexLayout, SiteAtTheOrigin) {
  int at_origin = 0;
  for (const auto& [id, xy] : sites_of(default_layout())) {
    if (xy.first == 0.0 && xy.second == 0.0) ++at_origin;
  }
  EXPECT_EQ(at_origin, 1);
}

TEST(HexLayout, EverySiteInsideTheArea) {
  for (const auto& [id, xy] : sites_of(default_layout())) {
    EXPECT_LE(std::fabs(xy.first), 3000.0 + 1e-9) << id;
    EXPECT_LE(std::fabs(xy.second), 3000.0 + 1e-9) << id;
  }
}

TEST(HexLayout, NearestNeighbourIsOneIsdAway) {
  const auto sites = sites_of(default_layout());
  for (const auto& [id, a] : sites) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& [other, b] : sites) {
      if (other != id)
        nearest = std::min(nearest, std::hypot(a.first - b.first, a.second - b.second));
    }
    EXPECT_NEAR(nearest, 1000.0, 1e-9) << "site " << id;
  }
}

TEST(HexLayout, SectorsIdsAndDefaults) {
  const Cells cells = default_layout();
  const double azimuths[] = {30.0, 150.0, 270.0};
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const Cell& c = cells[i];
    EXPECT_EQ(c.cell_id, static_cast<int>(i));
    EXPECT_EQ(c.site_id, static_cast<int>(i / 3));
    EXPECT_EQ(c.azimuth_deg, azimuths[i % 3]);
    EXPECT_EQ(c.height_m, 25.0);
    EXPECT_EQ(c.tilt_deg, 102.0);
    EXPECT_EQ(c.tx_power_dBm, 46.0);
    if (i % 3 != 0) {  // sectors of one site share the mast
      EXPECT_EQ(c.x_m, cells[i - 1].x_m);
      EXPECT_EQ(c.y_m, cells[i - 1].y_m);
    }
  }
}

TEST(HexLayout, FollowsTheConfig) {
  NetworkConfig network;
  network.isd_m = 500.0;
  network.area_m = {2000.0, 1000.0};
  network.bs_height_m = 30.0;
  network.tx_power_dBm = 43.0;
  network.sector_azimuths_deg = {0.0, 120.0, 240.0, 300.0};
  AntennaConfig antenna;
  antenna.electrical_tilt_deg = 96.0;
  const Cells cells = make_hex_layout(network, antenna);
  // Rows 433.01 m apart, |y| <= 500: rows -1..1. Row 0: x = -1000..1000 step 500 (5 sites);
  // rows +-1: x = -750..750 (4 sites each): 13 sites, 4 sectors = 52 cells.
  ASSERT_EQ(cells.size(), 52u);
  EXPECT_EQ(sites_of(cells).size(), 13u);
  for (const Cell& c : cells) {
    EXPECT_EQ(c.height_m, 30.0);
    EXPECT_EQ(c.tx_power_dBm, 43.0);
    EXPECT_EQ(c.tilt_deg, 96.0);
  }
  EXPECT_EQ(cells[3].azimuth_deg, 300.0);
}

}  // namespace
}  // namespace skylink
