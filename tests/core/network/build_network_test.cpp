// Tests of build_network (network/cells_csv.hpp): the scenario's layout switch.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "skylink/config/scenario.hpp"
#include "skylink/network/cells_csv.hpp"
#include "skylink/network/hex_layout.hpp"

namespace skylink {
namespace {

TEST(BuildNetwork, HexLayoutByDefault) {
  const Scenario s;
  const Cells cells = build_network(s);
  const Cells hex = make_hex_layout(s.network, s.antenna);
  ASSERT_EQ(cells.size(), hex.size());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    EXPECT_EQ(cells[i].x_m, hex[i].x_m);
    EXPECT_EQ(cells[i].y_m, hex[i].y_m);
    EXPECT_EQ(cells[i].azimuth_deg, hex[i].azimuth_deg);
  }
}

TEST(BuildNetwork, ReadsTheCsvPlanWithTheNetworkDefaultPower) {
  const std::string path = std::string(SKYLINK_BINARY_DIR) + "/build_network_test_cells.csv";
  {
    std::ofstream out(path);
    out << "cell_id,site_id,x_m,y_m,height_m,azimuth_deg,tilt_deg\n"
        << "10,1,0,0,30,0,100\n"
        << "11,1,0,0,30,120,100\n";
  }
  Scenario s;
  s.network.layout = "csv";
  s.network.cells_csv = path;
  s.network.tx_power_dBm = 40.0;
  const Cells cells = build_network(s);
  ASSERT_EQ(cells.size(), 2u);
  EXPECT_EQ(cells[1].cell_id, 11);
  EXPECT_EQ(cells[1].azimuth_deg, 120.0);
  EXPECT_EQ(cells[0].tx_power_dBm, 40.0);
}

TEST(BuildNetwork, MissingCsvThrowsInputError) {
  Scenario s;
  s.network.layout = "csv";
  s.network.cells_csv = "no/such/cells.csv";
  try {
    build_network(s);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    ASSERT_EQ(e.errors().size(), 1u);
    EXPECT_EQ(e.errors()[0].field, "network.cells_csv");
    EXPECT_EQ(e.errors()[0].value, "no/such/cells.csv");
  }
}

}  // namespace
}  // namespace skylink
