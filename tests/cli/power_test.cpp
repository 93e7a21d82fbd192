// `skylink power`: the propulsion power curve of Zeng, Xu, Zhang 2019, Eq. (12).
#include <gtest/gtest.h>

#include <cmath>

#include "cli_test_support.hpp"
#include "skylink/power/rotary_wing_power.hpp"

namespace skylink::test {
namespace {

// The number after "key=" in a summary line.
double summary_value(const std::string& line, const std::string& key) {
  const std::size_t at = line.find(key + "=");
  EXPECT_NE(at, std::string::npos) << key << " missing from " << line;
  if (at == std::string::npos) return NAN;
  const std::size_t begin = at + key.size() + 1;
  return number(line.substr(begin, line.find_first_of(" \n", begin) - begin));
}

class CliPower : public CliTest {};

TEST_F(CliPower, CurveFromZeroToVmaxInTenthsOfAMetrePerSecond) {
  const CliResult r = run({"power", "--out", file("power.csv")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = read_csv(path("power.csv"));
  ASSERT_EQ(rows.size(), 302u);  // header + 0, 0.1, ..., 30 (v_max of the paper's scenario)
  EXPECT_EQ(rows[0], (std::vector<std::string>{"v_mps", "power_W", "energy_per_m_J"}));

  const RotaryWingPower model{PowerConfig{}};
  for (std::size_t k = 0; k <= 300; ++k) {
    const auto& row = rows[k + 1];
    ASSERT_EQ(row.size(), 3u);
    const double v = static_cast<double>(k) / 10.0;
    EXPECT_EQ(number(row[0]), v);
    EXPECT_EQ(number(row[1]), model.power_W(v)) << "v = " << v;
    if (k == 0) {
      EXPECT_EQ(row[2], "inf");  // hovering covers no distance
    } else {
      EXPECT_EQ(number(row[2]), model.energy_per_m_J(v)) << "v = " << v;
    }
  }
  EXPECT_EQ(rows.back()[0], "30");

  // With --out the summary line goes to stdout. Hover power P0 + Pi = 79.856 + 88.628 W.
  EXPECT_NEAR(summary_value(r.out, "hover_power_W"), 168.484, 1e-9) << r.out;
  EXPECT_EQ(summary_value(r.out, "hover_power_W"), model.hover_power_W());
  const double v_me = summary_value(r.out, "V_me_mps");
  EXPECT_GT(v_me, 5.0);
  EXPECT_LT(v_me, 15.0);
  EXPECT_LT(v_me, summary_value(r.out, "V_mr_mps"));  // range speed above endurance speed
}

TEST_F(CliPower, TableOnStdoutSummaryOnStderr) {
  const std::string config =
      write("slow.yaml", "uav:\n  v_max_mps: 20\n  power:\n    induced_power_W: 10\n");
  const CliResult r = run({"power", "--config", config});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = parse_csv_text(r.out);
  ASSERT_EQ(rows.size(), 202u);  // header + 0 .. 20 m/s
  EXPECT_EQ(rows.back()[0], "20");
  // P(0) = P0 + Pi = 79.856 + 10 W, in the table and in the summary.
  PowerConfig changed;
  changed.induced_power_W = 10.0;
  const RotaryWingPower model(changed);
  EXPECT_EQ(number(rows[1][1]), model.hover_power_W());
  EXPECT_NEAR(number(rows[1][1]), 89.856, 1e-12);
  EXPECT_EQ(number(rows.back()[1]), model.power_W(20.0));
  EXPECT_EQ(summary_value(r.err, "hover_power_W"), model.hover_power_W());
  EXPECT_EQ(r.out.find("hover_power_W"), std::string::npos);
}

}  // namespace
}  // namespace skylink::test
