// Tests of the cell-plan CSV reader and writer (network/cells_csv.hpp): round trip and the
// accepted forms.
#include "skylink/network/cells_csv.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <random>
#include <sstream>
#include <string>

#include "skylink/network/hex_layout.hpp"

namespace skylink {
namespace {

CellsLoad read_text(const std::string& text, double default_tx_power_dBm = 46.0) {
  std::istringstream in(text);
  return read_cells_csv(in, "cells.csv", default_tx_power_dBm);
}

void expect_bit_identical(const Cells& a, const Cells& b) {
  ASSERT_EQ(a.size(), b.size());
  auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].cell_id, b[i].cell_id) << i;
    EXPECT_EQ(a[i].site_id, b[i].site_id) << i;
    EXPECT_EQ(bits(a[i].x_m), bits(b[i].x_m)) << i;
    EXPECT_EQ(bits(a[i].y_m), bits(b[i].y_m)) << i;
    EXPECT_EQ(bits(a[i].height_m), bits(b[i].height_m)) << i;
    EXPECT_EQ(bits(a[i].azimuth_deg), bits(b[i].azimuth_deg)) << i;
    EXPECT_EQ(bits(a[i].tilt_deg), bits(b[i].tilt_deg)) << i;
    EXPECT_EQ(bits(a[i].tx_power_dBm), bits(b[i].tx_power_dBm)) << i;
  }
}

TEST(CellsCsv, HexLayoutRoundTripsBitExactly) {
  const Cells cells = make_hex_layout(NetworkConfig{}, AntennaConfig{});
  std::ostringstream out;
  write_cells_csv(out, cells);
  const CellsLoad load = read_text(out.str());
  ASSERT_TRUE(load.errors.empty()) << format_errors(load.errors);
  ASSERT_TRUE(load.cells.has_value());
  expect_bit_identical(*load.cells, cells);
}

TEST(CellsCsv, RandomCellsRoundTripBitExactly) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> xy(-9e6, 9e6);
  std::uniform_real_distribution<double> height(0.0, 300.0);
  std::uniform_real_distribution<double> azimuth(-360.0, 360.0);
  std::uniform_real_distribution<double> tilt(0.0, 180.0);
  std::uniform_real_distribution<double> power(-30.0, 80.0);
  std::uniform_int_distribution<int> site(0, 10'000'000);
  Cells cells;
  for (int i = 0; i < 500; ++i) {
    Cell c;
    c.cell_id = i * 7919;  // distinct
    c.site_id = site(rng);
    c.x_m = xy(rng);
    c.y_m = xy(rng) * 1e-9;  // small magnitudes too
    c.height_m = height(rng);
    c.azimuth_deg = azimuth(rng);
    c.tilt_deg = tilt(rng);
    c.tx_power_dBm = power(rng);
    cells.push_back(c);
  }
  cells[0].x_m = -0.0;  // the sign of zero survives
  std::ostringstream out;
  write_cells_csv(out, cells);
  const CellsLoad load = read_text(out.str());
  ASSERT_TRUE(load.errors.empty()) << format_errors(load.errors);
  expect_bit_identical(*load.cells, cells);
}

// Operators number cells with large ids: the 28-bit E-UTRAN cell identity reaches 2^28 - 1 =
// 268435455. The reader's integer check allows ids up to 2e9, and the writer writes any int,
// so such a cell plan must read back.
TEST(CellsCsv, LargeIdsRoundTrip) {
  Cell c;
  c.cell_id = 268'435'455;  // 2^28 - 1
  c.site_id = 20'000'000;
  const Cells cells{c};
  std::ostringstream out;
  write_cells_csv(out, cells);
  const CellsLoad load = read_text(out.str());
  ASSERT_TRUE(load.errors.empty()) << format_errors(load.errors);
  expect_bit_identical(*load.cells, cells);
}

TEST(CellsCsv, HeaderWithoutPowerUsesTheDefault) {
  const CellsLoad load = read_text(
      "cell_id,site_id,x_m,y_m,height_m,azimuth_deg,tilt_deg\n"
      "4,1,100,-200.5,25,30,102\n"
      "9,1,100,-200.5,25,150,102\n",
      43.0);
  ASSERT_TRUE(load.errors.empty()) << format_errors(load.errors);
  ASSERT_EQ(load.cells->size(), 2u);
  const Cell& c = (*load.cells)[0];
  EXPECT_EQ(c.cell_id, 4);
  EXPECT_EQ(c.site_id, 1);
  EXPECT_EQ(c.x_m, 100.0);
  EXPECT_EQ(c.y_m, -200.5);
  EXPECT_EQ(c.height_m, 25.0);
  EXPECT_EQ(c.azimuth_deg, 30.0);
  EXPECT_EQ(c.tilt_deg, 102.0);
  EXPECT_EQ(c.tx_power_dBm, 43.0);
  EXPECT_EQ((*load.cells)[1].azimuth_deg, 150.0);
}

TEST(CellsCsv, ColumnsInAnyOrderSpacesAndBlankLines) {
  const CellsLoad load = read_text(
      "tilt_deg, tx_power_dBm ,azimuth_deg,height_m,y_m,x_m,site_id,cell_id\r\n"
      "\n"
      " 100 , 40 , 270 , 30 , 2 , 1 , 5 , 6 \r\n"
      "\r\n");
  ASSERT_TRUE(load.errors.empty()) << format_errors(load.errors);
  ASSERT_EQ(load.cells->size(), 1u);
  const Cell& c = (*load.cells)[0];
  EXPECT_EQ(c.cell_id, 6);
  EXPECT_EQ(c.site_id, 5);
  EXPECT_EQ(c.x_m, 1.0);
  EXPECT_EQ(c.y_m, 2.0);
  EXPECT_EQ(c.height_m, 30.0);
  EXPECT_EQ(c.azimuth_deg, 270.0);
  EXPECT_EQ(c.tilt_deg, 100.0);
  EXPECT_EQ(c.tx_power_dBm, 40.0);
}

TEST(CellsCsv, FileThatDoesNotExist) {
  const CellsLoad load = read_cells_csv_file("no/such/dir/cells.csv", 46.0);
  EXPECT_FALSE(load.cells.has_value());
  ASSERT_EQ(load.errors.size(), 1u);
  EXPECT_EQ(load.errors[0].field, "network.cells_csv");
}

}  // namespace
}  // namespace skylink
