// `skylink map`: the grid, its summary and the two maps of the paper's Fig. 2.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>

#include "cli_test_support.hpp"
#include "skylink/link/link_model.hpp"
#include "skylink/network/cells_csv.hpp"

namespace skylink::test {
namespace {

class CliMap : public CliTest {};

TEST_F(CliMap, GridSummaryAndPlotsAgree) {
  const CliResult r = run(
      {"map", "--config", small_config(), "--step", "50", "--threads", "2", "--out", file("map")});
  ASSERT_EQ(r.exit_code, 0) << r.err;

  // x and y from -1000 to 1000 m in 50 m steps: 41 x 41 points, x varying fastest.
  const std::size_t nx = 41, ny = 41;
  const auto rows = read_csv(path("map/grid.csv"));
  ASSERT_EQ(rows.size(), nx * ny + 1);
  EXPECT_EQ(rows[0],
            (std::vector<std::string>{"x_m", "y_m", "h_m", "serving_cell", "rx_dBm", "sinr_dB",
                                      "se_bps_per_Hz", "rate_bps", "disconnected"}));
  auto at = [&](std::size_t i, std::size_t j) -> const std::vector<std::string>& {
    return rows[1 + j * nx + i];
  };
  EXPECT_EQ(number(at(0, 0)[0]), -1000.0);
  EXPECT_EQ(number(at(0, 0)[1]), -1000.0);
  EXPECT_EQ(number(at(1, 0)[0]), -950.0);
  EXPECT_EQ(number(at(0, 1)[1]), -950.0);
  EXPECT_EQ(number(at(nx - 1, ny - 1)[0]), 1000.0);
  EXPECT_EQ(number(at(nx - 1, ny - 1)[2]), 150.0);  // uav.altitude_m

  std::size_t disconnected = 0, handovers = 0;
  std::set<std::string> serving;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    ASSERT_EQ(rows[k].size(), 9u) << "row " << k;
    disconnected += rows[k][8] == "1" ? 1 : 0;
    serving.insert(rows[k][3]);
  }
  for (std::size_t j = 0; j < ny; ++j) {
    for (std::size_t i = 0; i + 1 < nx; ++i) handovers += at(i, j)[3] != at(i + 1, j)[3];
  }
  for (std::size_t i = 0; i < nx; ++i) {
    for (std::size_t j = 0; j + 1 < ny; ++j) handovers += at(i, j)[3] != at(i, j + 1)[3];
  }
  // Straight flights along every row and column: 2 * 41 * 40 steps of 50 m = 164 km.
  const double flown_km = 2.0 * 41.0 * 40.0 * 0.05;

  const nlohmann::json summary = nlohmann::json::parse(read_text(path("map/summary.json")));
  EXPECT_EQ(summary.at("points").get<std::size_t>(), nx * ny);
  EXPECT_DOUBLE_EQ(summary.at("disconnected_fraction").get<double>(),
                   static_cast<double>(disconnected) / static_cast<double>(nx * ny));
  EXPECT_EQ(summary.at("serving_cells").get<std::size_t>(), serving.size());
  EXPECT_EQ(summary.at("handovers").get<std::size_t>(), handovers);
  EXPECT_DOUBLE_EQ(summary.at("flown_km").get<double>(), flown_km);
  EXPECT_DOUBLE_EQ(summary.at("handovers_per_km").get<double>(),
                   static_cast<double>(handovers) / flown_km);
  EXPECT_GT(serving.size(), 1u);

  // A few grid points against the in-process model (rx and SINR are kept as float).
  const Scenario scenario = small_cli_scenario();
  const LinkModel model(scenario, build_network(scenario));
  LinkWorkspace ws = model.make_workspace();
  for (const auto& [i, j] :
       {std::pair<std::size_t, std::size_t>{0, 0}, {20, 20}, {7, 33}, {40, 3}}) {
    const LinkMetrics m = model.evaluate(
        {-1000.0 + 50.0 * static_cast<double>(i), -1000.0 + 50.0 * static_cast<double>(j), 150.0},
        ws);
    EXPECT_EQ(at(i, j)[3], std::to_string(m.serving_cell_id));
    EXPECT_EQ(number(at(i, j)[4]), static_cast<double>(static_cast<float>(m.rx_dBm)));
    EXPECT_EQ(number(at(i, j)[7]), m.rate_bps);
  }

  EXPECT_TRUE(is_png(path("map/coverage.png")));
  EXPECT_TRUE(is_png(path("map/cells.png")));
}

TEST_F(CliMap, BadOptionsExitTwoNamingThem) {
  const CliResult step =
      run({"map", "--config", small_config(), "--step", "0", "--out", file("m")});
  EXPECT_EQ(step.exit_code, 2);
  EXPECT_NE(step.err.find("--step"), std::string::npos) << step.err;
  const CliResult height =
      run({"map", "--config", small_config(), "--height", "301", "--out", file("m")});
  EXPECT_EQ(height.exit_code, 2);
  EXPECT_NE(height.err.find("--height"), std::string::npos) << height.err;
}

}  // namespace
}  // namespace skylink::test
