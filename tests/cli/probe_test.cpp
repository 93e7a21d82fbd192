// `skylink probe`: one output row per input point, equal to the in-process link model, and
// every bad input row reported by field and row with exit code 2.
#include <gtest/gtest.h>

#include "cli_test_support.hpp"
#include "skylink/common/csv.hpp"
#include "skylink/link/link_model.hpp"
#include "skylink/network/cells_csv.hpp"

namespace skylink::test {
namespace {

constexpr const char* kHeader =
    "x_m,y_m,h_m,serving_cell,rx_dBm,sinr_dB,se_bps_per_Hz,rate_bps,disconnected";

class CliProbe : public CliTest {};

TEST_F(CliProbe, RowsEqualTheInProcessLinkModel) {
  const std::vector<Position3> points{{0.0, 0.0, 150.0},      {250.5, -730.0, 100.0},
                                      {-900.0, 880.0, 22.6},  {1000.0, 1000.0, 300.0},
                                      {123.456, 0.001, 60.0}, {-3000.0, 2500.0, 150.0}};
  std::string csv = "x_m,y_m,h_m\n";
  for (const Position3& p : points) {
    csv += format_number(p.x_m) + "," + format_number(p.y_m) + "," + format_number(p.z_m) + "\n";
  }
  const std::string points_csv = write("points.csv", csv);
  const CliResult r = run(
      {"probe", "--config", small_config(), "--points", points_csv, "--out", file("probe.csv")});
  ASSERT_EQ(r.exit_code, 0) << r.err;

  const std::string text = read_text(path("probe.csv"));
  EXPECT_EQ(text.substr(0, text.find('\n')), kHeader);
  const auto rows = parse_csv_text(text);
  ASSERT_EQ(rows.size(), points.size() + 1);

  const Scenario scenario = small_cli_scenario();
  const LinkModel model(scenario, build_network(scenario));
  LinkWorkspace ws = model.make_workspace();
  for (std::size_t k = 0; k < points.size(); ++k) {
    SCOPED_TRACE("point " + std::to_string(k));
    const auto& row = rows[k + 1];
    ASSERT_EQ(row.size(), 9u);
    const LinkMetrics m = model.evaluate(points[k], ws);
    // Shortest round-trip numbers: every value reads back bit for bit.
    EXPECT_EQ(number(row[0]), points[k].x_m);
    EXPECT_EQ(number(row[1]), points[k].y_m);
    EXPECT_EQ(number(row[2]), points[k].z_m);
    EXPECT_EQ(row[3], std::to_string(m.serving_cell_id));
    EXPECT_EQ(number(row[4]), m.rx_dBm);
    EXPECT_EQ(number(row[5]), m.sinr_dB);
    EXPECT_EQ(number(row[6]), m.se_bps_per_Hz);
    EXPECT_EQ(number(row[7]), m.rate_bps);
    EXPECT_EQ(row[8], m.disconnected ? "1" : "0");
  }
}

TEST_F(CliProbe, WritesToStdoutWithoutOut) {
  const std::string points_csv = write("points.csv", "x_m,y_m,h_m\n10,20,150\n");
  const CliResult r = run({"probe", "--config", small_config(), "--points", points_csv});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = parse_csv_text(r.out);
  ASSERT_EQ(rows.size(), 2u) << r.out;
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')), kHeader);
  EXPECT_EQ(rows[1][0], "10");
}

struct BadPoints {
  const char* name;
  const char* csv;
  const char* field;  // what stderr must name: file:row.field
  const char* value;
};

void PrintTo(const BadPoints& bad, std::ostream* os) {
  *os << bad.name;
}

class CliProbeBadInput : public CliTest, public ::testing::WithParamInterface<BadPoints> {};

TEST_P(CliProbeBadInput, ExitsTwoNamingFieldAndRow) {
  const std::string points_csv = write("points.csv", GetParam().csv);
  const CliResult r = run(
      {"probe", "--config", small_config(), "--points", points_csv, "--out", file("probe.csv")});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(std::string("points.csv:") + GetParam().field), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(std::string("got ") + GetParam().value), std::string::npos) << r.err;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CliProbeBadInput,
    ::testing::Values(BadPoints{"TooLow", "x_m,y_m,h_m\n0,0,150\n0,0,20\n", "3.h_m", "20"},
                      BadPoints{"TooHigh", "x_m,y_m,h_m\n0,0,301\n", "2.h_m", "301"},
                      BadPoints{"AtTheFloor", "x_m,y_m,h_m\n0,0,22.5\n", "2.h_m", "22.5"},
                      BadPoints{"NotANumber", "x_m,y_m,h_m\n5,abc,150\n", "2.y_m", "abc"},
                      BadPoints{"MissingColumn", "x_m,y_m,h_m\n0,0,150\n1,2\n", "3.row",
                                "2 columns"},
                      BadPoints{"BadHeader", "x,y,h\n0,0,150\n", "1.header", "x,y,h"}),
    [](const auto& test_info) { return std::string(test_info.param.name); });

TEST_F(CliProbe, ReportsEveryBadRowAtOnce) {
  const std::string points_csv = write("points.csv", "x_m,y_m,h_m\n0,0,20\n0,0,150\nx,0,150\n");
  const CliResult r = run({"probe", "--config", small_config(), "--points", points_csv});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("points.csv:2.h_m"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("points.csv:4.x_m"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace skylink::test
