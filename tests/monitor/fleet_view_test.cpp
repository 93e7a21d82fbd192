#include "skylink/monitor/fleet_view.hpp"

#include <gtest/gtest.h>

#include "monitor_samples.hpp"

namespace skylink::monitor {
namespace {

using testing::kOtherService;
using testing::kOwner;
using testing::kpi;
using testing::kService;
using testing::kStranger;
using testing::status;

std::size_t count(const FleetView& view, UavState state) {
  return view.state_counts()[static_cast<std::size_t>(state)];
}

UavState state_of(const FleetView& view, std::uint32_t id) {
  return view.uav(id).value().state;
}

TEST(FleetView, FollowsAMissionFromAcceptanceToDone) {
  FleetView view;
  view.on_status(status(17, kOwner, true), true, kService);
  EXPECT_EQ(state_of(view, 17), UavState::accepted);
  EXPECT_EQ(view.uav(17)->segments, 40U);
  view.on_kpi(kpi(17, 0, 0.0), kService);
  EXPECT_EQ(state_of(view, 17), UavState::connected);
  view.on_kpi(kpi(17, 1, 0.5), kService);  // half of the segment below r_t: the threshold
  EXPECT_EQ(state_of(view, 17), UavState::disconnected);
  view.on_kpi(kpi(17, 2, 0.1, false, msg::NO_CELL), kService);
  EXPECT_EQ(state_of(view, 17), UavState::disconnected);
  view.on_kpi(kpi(17, 3, 0.0, true), kService);
  EXPECT_EQ(state_of(view, 17), UavState::done);
  const UavView u = *view.uav(17);
  EXPECT_EQ(u.kpis_heard, 4U);
  EXPECT_EQ(u.kpis_missed, 0U);
  EXPECT_DOUBLE_EQ(u.disconnected_s, (0.0 + 0.5 + 0.1 + 0.0) * 2.0);
  ASSERT_EQ(u.history.size(), 4U);
  EXPECT_EQ(u.history.back().segment_index, 3U);
  EXPECT_FLOAT_EQ(u.history.back().mean_speed_mps, 5.0F);
  EXPECT_EQ(count(view, UavState::done), 1U);
  EXPECT_EQ(view.counters().kpis, 4U);
}

TEST(FleetView, TheThresholdIsConfigurable) {
  FleetViewConfig config;
  config.disconnected_rho_d = 0.9;
  FleetView view(config);
  view.on_status(status(1, kOwner, true), true, kService);
  view.on_kpi(kpi(1, 0, 0.8), kService);
  EXPECT_EQ(state_of(view, 1), UavState::connected);
}

TEST(FleetView, AnotherWritersRejectionDoesNotTouchAFlyingUav) {
  FleetView view;
  view.on_status(status(5, kOwner, true), true, kService);
  view.on_kpi(kpi(5, 0), kService);
  view.on_status(status(5, kStranger, false, msg::REASON_WRONG_WRITER, "taken"), true, kService);
  EXPECT_EQ(state_of(view, 5), UavState::connected);
  EXPECT_EQ(view.uav(5)->reason, "");
}

TEST(FleetView, ARejectedRegistrationShowsItsReason) {
  FleetView view;
  view.on_status(status(6, kOwner, false, msg::REASON_INVALID_FIELD, "altitude_m=500"), true,
                 kService);
  const UavView u = *view.uav(6);
  EXPECT_EQ(u.state, UavState::rejected);
  EXPECT_EQ(u.reason_code, msg::REASON_INVALID_FIELD);
  EXPECT_EQ(u.reason, "altitude_m=500");
}

TEST(FleetView, ExpiryEndsTheMissionAndALateKpiDoesNotReviveIt) {
  FleetView view;
  view.on_status(status(8, kOwner, true), true, kService);
  view.on_kpi(kpi(8, 0), kService);
  view.on_status(status(8, kOwner, false, msg::REASON_EXPIRED, "silent"), true, kService);
  EXPECT_EQ(state_of(view, 8), UavState::expired);
  view.on_kpi(kpi(8, 1), kService);
  EXPECT_EQ(state_of(view, 8), UavState::expired);
  EXPECT_EQ(view.uav(8)->latest->segment_index(), 1U);  // still shows where it was
}

TEST(FleetView, KpisOfAnotherParticipantThanTheAcceptingServiceAreNotShown) {
  FleetView view;
  view.on_status(status(9, kOwner, true), true, kService);
  view.on_kpi(kpi(9, 0), kService);
  view.on_kpi(kpi(9, 5, 1.0, true), kOtherService);  // a forged "done"
  EXPECT_EQ(state_of(view, 9), UavState::connected);
  EXPECT_EQ(view.uav(9)->latest->segment_index(), 0U);
  EXPECT_EQ(view.counters().foreign_kpis, 1U);
}

TEST(FleetView, StaleKpisAreDroppedAndGapsCounted) {
  FleetView view;
  view.on_status(status(3, kOwner, true), true, kService);
  view.on_kpi(kpi(3, 0), kService);
  view.on_kpi(kpi(3, 3), kService);
  view.on_kpi(kpi(3, 2), kService);
  view.on_kpi(kpi(3, 3), kService);
  const UavView u = *view.uav(3);
  EXPECT_EQ(u.latest->segment_index(), 3U);
  EXPECT_EQ(u.kpis_missed, 2U);
  EXPECT_EQ(u.kpis_heard, 2U);
  EXPECT_EQ(view.counters().stale_kpis, 2U);
}

TEST(FleetView, AWithdrawnStatusOfAFlyingUavIsLostUnlessNeverSeenFlying) {
  FleetView view;
  view.on_status(status(1, kOwner, true), true, kService);
  view.on_kpi(kpi(1, 0), kService);
  view.on_status(status(2, kOwner, true), true, kService);
  view.on_status(status(3, kOwner, true), true, kService);
  view.on_kpi(kpi(3, 0, 0.0, true), kService);
  for (const std::uint32_t id : {1U, 2U, 3U})
    view.on_status(status(id, kOwner, true), false, kService);
  EXPECT_EQ(state_of(view, 1), UavState::lost);
  EXPECT_FALSE(view.uav(2).has_value());  // how it ended is not known
  EXPECT_EQ(state_of(view, 3), UavState::done);
  view.on_status(status(4, kOwner, true), false, kService);  // never heard of
  EXPECT_FALSE(view.uav(4).has_value());
}

TEST(FleetView, ANewAcceptanceAfterAFinishedMissionStartsAgain) {
  FleetView view;
  view.on_status(status(4, kOwner, true), true, kService);
  view.on_kpi(kpi(4, 0, 0.0, true), kService);
  view.on_status(status(4, kOwner, true), true, kService);
  const UavView u = *view.uav(4);
  EXPECT_EQ(u.state, UavState::accepted);
  EXPECT_FALSE(u.latest.has_value());
  EXPECT_TRUE(u.history.empty());
}

TEST(FleetView, TheSameAcceptanceAgainChangesNothing) {
  FleetView view;
  view.on_status(status(4, kOwner, true), true, kService);
  view.on_kpi(kpi(4, 0), kService);
  view.on_status(status(4, kOwner, true), true, kService);
  EXPECT_EQ(view.uav(4)->kpis_heard, 1U);
}

TEST(FleetView, KpisBeforeTheirStatusAreKept) {
  FleetView view;
  view.on_kpi(kpi(4, 0), kService);
  view.on_status(status(4, kOwner, true), true, kService);
  EXPECT_EQ(state_of(view, 4), UavState::connected);
  EXPECT_EQ(view.uav(4)->segments, 40U);
}

TEST(FleetView, UavsPastTheBoundAreCountedNotKept) {
  FleetViewConfig config;
  config.max_uavs = 2;
  FleetView view(config);
  for (std::uint32_t id = 1; id <= 4; ++id) view.on_kpi(kpi(id, 0), kService);
  EXPECT_EQ(view.uavs().size(), 2U);
  EXPECT_EQ(view.counters().untracked, 2U);
}

TEST(FleetView, HistoryKeepsTheLatestSegments) {
  FleetViewConfig config;
  config.history_segments = 3;
  FleetView view(config);
  for (std::uint32_t s = 0; s < 10; ++s) view.on_kpi(kpi(1, s), kService);
  const UavView u = *view.uav(1);
  ASSERT_EQ(u.history.size(), 3U);
  EXPECT_EQ(u.history.front().segment_index, 7U);
  EXPECT_EQ(u.history.back().segment_index, 9U);
}

TEST(FleetView, ADeltaHoldsOnlyWhatChanged) {
  FleetView view;
  view.on_kpi(kpi(1, 0), kService);
  view.on_kpi(kpi(2, 0), kService);
  const FleetDelta first = view.delta_since(0);
  EXPECT_EQ(first.dots.size(), 2U);
  view.on_kpi(kpi(2, 1), kService);
  const FleetDelta next = view.delta_since(first.revision);
  ASSERT_EQ(next.dots.size(), 1U);
  EXPECT_EQ(next.dots[0].uav_id, 2U);
  EXPECT_GT(next.revision, first.revision);
}

TEST(FleetView, CommandsAreCountedAndMakeNoUavKnown) {
  FleetView view;
  view.count_commands(1);
  view.count_commands(256);  // a batch
  EXPECT_EQ(view.counters().commands, 257U);
  EXPECT_TRUE(view.uavs().empty());
}

}  // namespace
}  // namespace skylink::monitor
