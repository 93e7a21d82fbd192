// The monitor's text outputs: echo's JSON and YAML, top's table, and the rate meter.
#include <gtest/gtest.h>

#include <cstring>
#include <sstream>

#include "monitor_samples.hpp"
#include "skylink/monitor/kpi_format.hpp"
#include "skylink/monitor/rate_meter.hpp"
#include "skylink/monitor/top_table.hpp"

namespace skylink::monitor {
namespace {

msg::LinkKpi every_field_set() {
  msg::LinkKpi k;
  k.uav_id(17);
  k.segment_index(3);
  k.x_m(0.1);
  k.y_m(-1234.5678901234567);
  k.z_m(150.0);
  k.serving_cell(42);
  k.mean_sinr_dB(-2.631700284144125);
  k.mean_rate_bps(112320.02400518801);
  k.rho_d(1.0 / 3.0);
  k.ho_count_segment(1);
  k.ho_count_total(9);
  k.ho_failures_segment(2);
  k.rlf_count_segment(3);
  k.ping_pongs_segment(4);
  k.interruption_s(0.05);
  k.mean_power_W(354.7874224926627);
  k.energy_J(592.4949955627467);
  k.duration_s(1.67);
  k.distance_m(50.0);
  k.next_v_lo_mps(20.0);
  k.next_v_hi_mps(30.0);
  k.done(true);
  return k;
}

TEST(KpiFormat, JsonCarriesEveryFieldBitForBit) {
  const msg::LinkKpi k = every_field_set();
  const auto json = nlohmann::json::parse(kpi_to_json(k).dump());
  EXPECT_EQ(json.size(), 22U);  // every LinkKpi field
  EXPECT_EQ(json["uav_id"], 17);
  EXPECT_EQ(json["serving_cell"], 42);
  EXPECT_EQ(json["done"], true);
  EXPECT_EQ(json["ping_pongs_segment"], 4);
  const double y = json["y_m"], y_sent = k.y_m();
  const double rho = json["rho_d"], rho_sent = k.rho_d();
  EXPECT_EQ(std::memcmp(&y, &y_sent, sizeof y), 0);
  EXPECT_EQ(std::memcmp(&rho, &rho_sent, sizeof rho), 0);
  EXPECT_EQ(json["mean_sinr_dB"].get<double>(), k.mean_sinr_dB());
}

TEST(KpiFormat, YamlIsOneDocumentPerKpi) {
  const std::string yaml = kpi_to_yaml(every_field_set());
  std::istringstream lines(yaml);
  std::string line;
  std::vector<std::string> all;
  while (std::getline(lines, line)) all.push_back(line);
  ASSERT_EQ(all.size(), 23U);
  EXPECT_EQ(all.front(), "uav_id: 17");
  EXPECT_EQ(all[5], "serving_cell: 42");
  EXPECT_EQ(all.back(), "---");
}

UavView uav(std::uint32_t id, double sinr_dB, double disconnected_s, std::uint32_t handovers) {
  UavView u;
  u.uav_id = id;
  u.state = UavState::connected;
  u.segments = 40;
  msg::LinkKpi k = testing::kpi(id, 4);
  k.mean_sinr_dB(sinr_dB);
  k.ho_count_total(handovers);
  u.latest = k;
  u.disconnected_s = disconnected_s;
  return u;
}

// The uav ids of the table's rows, top to bottom.
std::vector<std::uint32_t> row_ids(const std::string& table) {
  std::istringstream lines(table);
  std::string line;
  std::vector<std::uint32_t> ids;
  std::getline(lines, line);  // fleet line
  std::getline(lines, line);  // header
  while (std::getline(lines, line)) {
    if (line.empty() || line[0] == '(') continue;
    ids.push_back(static_cast<std::uint32_t>(std::stoul(line)));
  }
  return ids;
}

TEST(TopTable, SortsTheUavsAnOperatorShouldSeeFirst) {
  UavView waiting;
  waiting.uav_id = 1;  // no KPI yet: last whatever the order
  const std::vector<UavView> uavs{waiting, uav(2, 5.0, 1.0, 3), uav(3, -4.0, 9.0, 1),
                                  uav(4, 0.0, 4.0, 7)};
  const StateCounts counts{};
  EXPECT_EQ(row_ids(render_top(uavs, counts, {}, TopSort::sinr, 10)),
            (std::vector<std::uint32_t>{3, 4, 2, 1}));
  EXPECT_EQ(row_ids(render_top(uavs, counts, {}, TopSort::disconnected, 10)),
            (std::vector<std::uint32_t>{3, 4, 2, 1}));
  EXPECT_EQ(row_ids(render_top(uavs, counts, {}, TopSort::handovers, 10)),
            (std::vector<std::uint32_t>{4, 2, 3, 1}));
  EXPECT_EQ(row_ids(render_top(uavs, counts, {}, TopSort::uav, 10)),
            (std::vector<std::uint32_t>{1, 2, 3, 4}));
}

TEST(TopTable, ShowsTheFleetLineAndAtMostTheRowsAskedFor) {
  StateCounts counts{};
  counts[static_cast<std::size_t>(UavState::connected)] = 3;
  const std::vector<UavView> uavs{uav(2, 5.0, 1.0, 3), uav(3, -4.0, 9.0, 1), uav(4, 0.0, 4.0, 7)};
  const std::string table = render_top(uavs, counts, {123.4, 8}, TopSort::uav, 2);
  EXPECT_NE(table.find("UAVs 3: accepted 0 connected 3 disconnected 0"), std::string::npos);
  EXPECT_NE(table.find("KPIs 123/s, sample 1 in 8"), std::string::npos);
  EXPECT_EQ(row_ids(table), (std::vector<std::uint32_t>{2, 3}));
  EXPECT_NE(table.find("(1 more)"), std::string::npos);
  EXPECT_NE(table.find("5/40"), std::string::npos);  // segment_index 4 is the fifth of 40
}

TEST(TopTable, ParsesTheSortKeys) {
  EXPECT_EQ(parse_top_sort("handovers"), TopSort::handovers);
  EXPECT_FALSE(parse_top_sort("speed").has_value());
}

TEST(RateMeter, IsTheCountersGrowthOverTheWindow) {
  using Clock = RateMeter::Clock;
  RateMeter meter(std::chrono::seconds(2));
  const Clock::time_point t0{};
  EXPECT_EQ(meter.per_second(), 0.0);
  meter.add(t0, 0);
  meter.add(t0 + std::chrono::seconds(1), 100);
  EXPECT_DOUBLE_EQ(meter.per_second(), 100.0);
  meter.add(t0 + std::chrono::seconds(2), 400);
  meter.add(t0 + std::chrono::seconds(3), 700);  // the reading at 0 s leaves the window
  EXPECT_DOUBLE_EQ(meter.per_second(), 300.0);
  EXPECT_DOUBLE_EQ(meter.span_s(), 2.0);
}

}  // namespace
}  // namespace skylink::monitor
