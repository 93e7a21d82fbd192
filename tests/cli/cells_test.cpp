// `skylink cells`: the network written as CSV reads back to the same cells.
#include <gtest/gtest.h>

#include "cli_test_support.hpp"
#include "skylink/network/cells_csv.hpp"

namespace skylink::test {
namespace {

class CliCells : public CliTest {};

TEST_F(CliCells, OutputReadsBackToTheNetwork) {
  const CliResult r = run({"cells", "--config", small_config(), "--out", file("cells.csv")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Scenario scenario = small_cli_scenario();
  const Cells expected = build_network(scenario);
  const CellsLoad load = read_cells_csv_file(file("cells.csv"), scenario.network.tx_power_dBm);
  ASSERT_TRUE(load.cells.has_value()) << format_errors(load.errors);
  const Cells& cells = *load.cells;
  ASSERT_EQ(cells.size(), expected.size());
  ASSERT_GT(cells.size(), 3u);
  for (std::size_t k = 0; k < cells.size(); ++k) {
    SCOPED_TRACE("cell " + std::to_string(k));
    EXPECT_EQ(cells[k].cell_id, expected[k].cell_id);
    EXPECT_EQ(cells[k].site_id, expected[k].site_id);
    EXPECT_EQ(cells[k].x_m, expected[k].x_m);
    EXPECT_EQ(cells[k].y_m, expected[k].y_m);
    EXPECT_EQ(cells[k].height_m, expected[k].height_m);
    EXPECT_EQ(cells[k].azimuth_deg, expected[k].azimuth_deg);
    EXPECT_EQ(cells[k].tilt_deg, expected[k].tilt_deg);
    EXPECT_EQ(cells[k].tx_power_dBm, expected[k].tx_power_dBm);
  }
}

TEST_F(CliCells, WrittenPlanServesAsACsvLayout) {
  ASSERT_EQ(run({"cells", "--config", small_config(), "--out", file("cells.csv")}).exit_code, 0);
  // The same network, read from the file: probing gives the same result as the hex layout.
  const std::string csv_config = write("csv.yaml",
                                       "network:\n  area_m: [2000, 2000]\n  layout: csv\n"
                                       "  cells_csv: cells.csv\n");
  const std::string points = write("points.csv", "x_m,y_m,h_m\n100,-200,150\n-640,310,80\n");
  const CliResult hex = run({"probe", "--config", small_config(), "--points", points});
  const CliResult csv = run({"probe", "--config", csv_config, "--points", points});
  ASSERT_EQ(hex.exit_code, 0) << hex.err;
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  EXPECT_EQ(csv.out, hex.out);
}

}  // namespace
}  // namespace skylink::test
