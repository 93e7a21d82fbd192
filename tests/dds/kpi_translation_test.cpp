// dds/ kpi_translation: SegmentResult <-> LinkKpi, speed matching and ranges.
#include "skylink/dds/kpi_translation.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <vector>

namespace skylink::dds {
namespace {

SegmentResult segment() {
  SegmentResult s;
  s.index = 4;
  s.arm = 6;
  s.entry_speed_mps = 5.0;
  s.speed_mps = 7.0;
  s.duration_s = 12.5;
  s.distance_m = 50.0;
  s.energy_J = 2000.25;
  s.mean_power_W = 160.02;
  s.disconnected_s = 2.5;
  s.rho_d = 0.2;
  s.ho_count = 2;
  s.ho_total = 9;
  s.ho_failures = 3;  // the a3 model's events: distinct, so that no two fields can be swapped
  s.rlf_count = 5;
  s.ping_pongs = 7;
  s.interruption_s = 0.375;
  s.mean_sinr_dB = -1.5;
  s.mean_rate_bps = 3.25e5;
  s.serving_cells = {17, 4, 23};
  s.end_position = {-120.5, 64.25};
  s.done = false;
  return s;
}

TEST(KpiTranslation, EveryFieldOfTheSegment) {
  const msg::LinkKpi k = to_dds_kpi(42, segment(), 150.0, {3.0, 11.0});
  EXPECT_EQ(k.uav_id(), 42u);
  EXPECT_EQ(k.segment_index(), 4u);
  EXPECT_EQ(k.x_m(), -120.5);
  EXPECT_EQ(k.y_m(), 64.25);
  EXPECT_EQ(k.z_m(), 150.0);
  EXPECT_EQ(k.serving_cell(), 23);  // the last serving cell: the one at the segment end
  EXPECT_EQ(k.mean_sinr_dB(), -1.5);
  EXPECT_EQ(k.mean_rate_bps(), 3.25e5);
  EXPECT_EQ(k.rho_d(), 0.2);
  EXPECT_EQ(k.ho_count_segment(), 2u);
  EXPECT_EQ(k.ho_count_total(), 9u);
  EXPECT_EQ(k.ho_failures_segment(), 3u);
  EXPECT_EQ(k.rlf_count_segment(), 5u);
  EXPECT_EQ(k.ping_pongs_segment(), 7u);
  EXPECT_EQ(k.interruption_s(), 0.375);
  EXPECT_EQ(k.mean_power_W(), 160.02);
  EXPECT_EQ(k.energy_J(), 2000.25);
  EXPECT_EQ(k.duration_s(), 12.5);
  EXPECT_EQ(k.distance_m(), 50.0);
  EXPECT_EQ(k.next_v_lo_mps(), 3.0);
  EXPECT_EQ(k.next_v_hi_mps(), 11.0);
  EXPECT_FALSE(k.done());

  SegmentResult none = segment();
  none.serving_cells.clear();
  EXPECT_EQ(to_dds_kpi(1, none, 150.0, {}).serving_cell(), msg::NO_CELL);
}

TEST(KpiTranslation, BackToTheAgentsSegmentResult) {
  const msg::LinkKpi k = to_dds_kpi(42, segment(), 150.0, {3.0, 11.0});
  const SegmentResult s = to_core_segment(k, {6, 7.0, 5.0, 81.25});
  EXPECT_EQ(s.index, 4u);
  EXPECT_EQ(s.arm, 6u);
  EXPECT_EQ(s.speed_mps, 7.0);
  EXPECT_EQ(s.entry_speed_mps, 5.0);
  EXPECT_EQ(s.start_time_s, 81.25);
  EXPECT_EQ(s.rho_d, 0.2);
  EXPECT_EQ(s.mean_power_W, 160.02);
  EXPECT_EQ(s.ho_count, 2u);
  EXPECT_EQ(s.ho_total, 9u);
  EXPECT_EQ(s.ho_failures, 3u);
  EXPECT_EQ(s.rlf_count, 5u);
  EXPECT_EQ(s.ping_pongs, 7u);
  EXPECT_EQ(s.interruption_s, 0.375);
  EXPECT_EQ(s.duration_s, 12.5);
  EXPECT_EQ(s.disconnected_s, 0.2 * 12.5);
  EXPECT_EQ(s.serving_cells, std::vector<std::int32_t>{23});
  EXPECT_EQ(s.end_position.x_m, -120.5);
  EXPECT_FALSE(s.done);
}

TEST(KpiTranslation, NoCellComesBackAsNoServingCell) {
  // Under the a3 model a UAV may have no cell for a whole segment (re-establishing after a
  // radio link failure): the agent takes the KPI, with no cell id made up for it.
  SegmentResult flown = segment();
  flown.serving_cells.clear();
  const msg::LinkKpi k = to_dds_kpi(42, flown, 150.0, {3.0, 11.0});
  ASSERT_EQ(k.serving_cell(), msg::NO_CELL);
  const SegmentResult s = to_core_segment(k, {6, 7.0, 5.0, 81.25});
  EXPECT_TRUE(s.serving_cells.empty());
  EXPECT_EQ(s.rlf_count, 5u);
}

TEST(KpiTranslation, NextSpeedRange) {
  const std::vector<double> speeds{1.0, 2.0, 3.0, 4.0, 5.0};
  const NextSpeedRange range = next_speed_range(speeds, {1, 2, 3});
  EXPECT_EQ(range.v_lo_mps, 2.0);
  EXPECT_EQ(range.v_hi_mps, 4.0);
  const NextSpeedRange done = next_speed_range(speeds, {});
  EXPECT_EQ(done.v_lo_mps, 0.0);
  EXPECT_EQ(done.v_hi_mps, 0.0);
}

TEST(KpiTranslation, SpeedsMatchWithinOneNanometrePerSecond) {
  const std::vector<double> speeds{1.0, 1.5, 2.0};
  EXPECT_EQ(arm_of_speed(speeds, 1.5), 1u);
  EXPECT_EQ(arm_of_speed(speeds, 1.5 + 1e-10), 1u);
  EXPECT_EQ(arm_of_speed(speeds, 1.5 - 1e-10), 1u);
  EXPECT_EQ(arm_of_speed(speeds, 1.5 + 1e-8), std::nullopt);
  EXPECT_EQ(arm_of_speed(speeds, 1.75), std::nullopt);
  EXPECT_EQ(arm_of_speed(speeds, std::numeric_limits<double>::quiet_NaN()), std::nullopt);
  EXPECT_EQ(arm_of_speed(speeds, std::numeric_limits<double>::infinity()), std::nullopt);
}

TEST(KpiTranslation, ArmsInRange) {
  const std::vector<double> speeds{1.0, 2.0, 3.0, 4.0, 5.0};
  EXPECT_EQ(arms_in_range(speeds, 2.0, 4.0), (std::vector<std::size_t>{1, 2, 3}));
  EXPECT_EQ(arms_in_range(speeds, 2.0 + 1e-10, 4.0 - 1e-10), (std::vector<std::size_t>{1, 2, 3}));
  EXPECT_EQ(arms_in_range(speeds, 2.5, 2.9), (std::vector<std::size_t>{}));
  const msg::SpeedCommand c = make_speed_command(3, 8, 4.0);
  EXPECT_EQ(c.uav_id(), 3u);
  EXPECT_EQ(c.segment_index(), 8u);
  EXPECT_EQ(c.speed_mps(), 4.0);
}

}  // namespace
}  // namespace skylink::dds
