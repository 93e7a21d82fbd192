// Tests of the cell-plan CSV reader's error reporting (network/cells_csv.hpp): every bad row
// and field reported with its line number, and nothing crashes on garbage.
#include <gtest/gtest.h>

#include <random>
#include <sstream>
#include <string>

#include "skylink/network/cells_csv.hpp"

namespace skylink {
namespace {

const std::string kHeader = "cell_id,site_id,x_m,y_m,height_m,azimuth_deg,tilt_deg,tx_power_dBm\n";

CellsLoad read_text(const std::string& text) {
  std::istringstream in(text);
  return read_cells_csv(in, "cells.csv", 46.0);
}

bool has_field(const CellsLoad& load, const std::string& field) {
  for (const FieldError& e : load.errors) {
    if (e.field == field) return true;
  }
  return false;
}

TEST(CellsCsvErrors, EmptyFile) {
  const CellsLoad load = read_text("");
  EXPECT_FALSE(load.cells.has_value());
  ASSERT_EQ(load.errors.size(), 1u);
  EXPECT_EQ(load.errors[0].field, "cells.csv:1.header");
}

TEST(CellsCsvErrors, HeaderOnly) {
  const CellsLoad load = read_text(kHeader);
  EXPECT_FALSE(load.cells.has_value());
  ASSERT_EQ(load.errors.size(), 1u);
  EXPECT_EQ(load.errors[0].field, "cells.csv:1.rows");
}

TEST(CellsCsvErrors, HeaderRequired) {
  // A data row where the header should be: every token is an unknown column and every
  // required column is missing.
  const CellsLoad load = read_text("0,0,0,0,25,30,102,46\n1,0,0,0,25,150,102,46\n");
  EXPECT_FALSE(load.cells.has_value());
  EXPECT_TRUE(has_field(load, "cells.csv:1.header"));
  EXPECT_TRUE(has_field(load, "cells.csv:1.cell_id"));
}

TEST(CellsCsvErrors, MissingColumnNamed) {
  const CellsLoad load = read_text("cell_id,site_id,x_m,y_m,height_m,azimuth_deg\n0,0,0,0,25,30\n");
  EXPECT_FALSE(load.cells.has_value());
  ASSERT_EQ(load.errors.size(), 1u);
  EXPECT_EQ(load.errors[0].field, "cells.csv:1.tilt_deg");
  EXPECT_EQ(load.errors[0].value, "");
  EXPECT_NE(load.errors[0].to_string().find("tilt_deg"), std::string::npos);
}

TEST(CellsCsvErrors, UnknownColumnRejected) {
  const CellsLoad load = read_text(
      "cell_id,site_id,x_m,y_m,height_m,azimuth_deg,tilt_deg,colour\n0,0,0,0,25,30,102,red\n");
  EXPECT_FALSE(load.cells.has_value());
  ASSERT_EQ(load.errors.size(), 1u);
  EXPECT_EQ(load.errors[0].field, "cells.csv:1.header");
  EXPECT_EQ(load.errors[0].value, "colour");
}

// A column named twice is ambiguous (which x_m is the position?) and must be refused, as an
// unknown column is; taking the last one silently hides the mistake.
TEST(CellsCsvErrors, DuplicateColumnRejected) {
  const CellsLoad load = read_text(
      "cell_id,site_id,x_m,y_m,height_m,azimuth_deg,tilt_deg,x_m\n0,0,10,0,25,30,102,20\n");
  EXPECT_FALSE(load.cells.has_value());
  EXPECT_TRUE(has_field(load, "cells.csv:1.header")) << format_errors(load.errors);
}

TEST(CellsCsvErrors, RowWithMissingColumnGivesItsLine) {
  const CellsLoad load = read_text(kHeader + "0,0,0,0,25,30,102,46\n1,0,0,0,25,150,102\n");
  EXPECT_FALSE(load.cells.has_value());
  ASSERT_EQ(load.errors.size(), 1u);
  EXPECT_EQ(load.errors[0].field, "cells.csv:3.row");
  EXPECT_EQ(load.errors[0].value, "7 columns");
}

TEST(CellsCsvErrors, BadNumberNamed) {
  const CellsLoad load = read_text(kHeader + "0,0,12.5x,0,25,30,102,46\n");
  EXPECT_FALSE(load.cells.has_value());
  ASSERT_EQ(load.errors.size(), 1u);
  EXPECT_EQ(load.errors[0].field, "cells.csv:2.x_m");
  EXPECT_EQ(load.errors[0].value, "12.5x");
}

TEST(CellsCsvErrors, OutOfRangeAndNonFiniteRejected) {
  const CellsLoad load = read_text(kHeader +
                                   "0,0,0,0,301,30,102,46\n"    // height_m > 300
                                   "1,0,0,0,25,30,181,46\n"     // tilt_deg > 180
                                   "2,0,inf,0,25,30,102,46\n"   // x_m not finite
                                   "3,0,0,0,25,30,102,nan\n"    // tx_power_dBm not finite
                                   "4,0.5,0,0,25,30,102,46\n"   // site_id not an integer
                                   "-1,0,0,0,25,30,102,46\n");  // cell_id negative
  EXPECT_FALSE(load.cells.has_value());
  ASSERT_EQ(load.errors.size(), 6u) << format_errors(load.errors);
  EXPECT_EQ(load.errors[0].field, "cells.csv:2.height_m");
  EXPECT_EQ(load.errors[1].field, "cells.csv:3.tilt_deg");
  EXPECT_EQ(load.errors[2].field, "cells.csv:4.x_m");
  EXPECT_EQ(load.errors[3].field, "cells.csv:5.tx_power_dBm");
  EXPECT_EQ(load.errors[4].field, "cells.csv:6.site_id");
  EXPECT_EQ(load.errors[5].field, "cells.csv:7.cell_id");
}

TEST(CellsCsvErrors, DuplicateCellIdRejected) {
  const CellsLoad load = read_text(kHeader + "7,0,0,0,25,30,102,46\n7,0,0,0,25,150,102,46\n");
  EXPECT_FALSE(load.cells.has_value());
  ASSERT_EQ(load.errors.size(), 1u);
  EXPECT_EQ(load.errors[0].field, "cells.csv:3.cell_id");
  EXPECT_EQ(load.errors[0].value, "7");
}

TEST(CellsCsvErrors, EveryErrorInTheFileIsReported) {
  const CellsLoad load = read_text(kHeader +
                                   "0,0,0,0,25,30,102,46\n"      // line 2: fine
                                   "1,0,abc,0,25,30,102,46\n"    // line 3: x_m
                                   "2,0,0,0,25,30\n"             // line 4: row (6 columns)
                                   "3,0,0,0,25,30,102,46\n"      // line 5: fine
                                   "0,0,0,0,25,30,102,46\n"      // line 6: duplicate cell_id
                                   "4,0,0,zz,-5,30,102,46\n"     // line 7: y_m and height_m
                                   "5,0,0,0,25,30,102,46,9\n");  // line 8: row (9 columns)
  EXPECT_FALSE(load.cells.has_value());
  ASSERT_EQ(load.errors.size(), 6u) << format_errors(load.errors);
  EXPECT_EQ(load.errors[0].field, "cells.csv:3.x_m");
  EXPECT_EQ(load.errors[1].field, "cells.csv:4.row");
  EXPECT_EQ(load.errors[2].field, "cells.csv:6.cell_id");
  EXPECT_EQ(load.errors[3].field, "cells.csv:7.y_m");
  EXPECT_EQ(load.errors[4].field, "cells.csv:7.height_m");
  EXPECT_EQ(load.errors[5].field, "cells.csv:8.row");
}

TEST(CellsCsvErrors, GarbageNeverCrashes) {
  std::mt19937_64 rng(99);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<int> length(0, 400);
  const std::string alphabet = "0123456789,.-+e\n\r \tabcxyz_";
  std::uniform_int_distribution<std::size_t> pick(0, alphabet.size() - 1);
  for (int trial = 0; trial < 300; ++trial) {
    std::string text = trial % 3 == 0 ? kHeader : "";
    const int n = length(rng);
    for (int i = 0; i < n; ++i) {
      text += trial % 2 == 0 ? static_cast<char>(byte(rng)) : alphabet[pick(rng)];
    }
    const CellsLoad load = read_text(text);
    // Either cells and no errors, or errors and no cells.
    EXPECT_NE(load.cells.has_value(), !load.errors.empty()) << "trial " << trial;
  }
}

}  // namespace
}  // namespace skylink
