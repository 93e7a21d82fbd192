// Resume in the fleet store: a restarted service receives a flight's whole command history
// (TRANSIENT_LOCAL) and flies it again, one segment after another, writing only the KPIs
// the agent has not had; a history that cannot be flown ends the flight with
// REASON_RESUME_CONFLICT, naming why and how far it was flown (docs/dds.md, "When the
// service restarts").
#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <variant>
#include <vector>

#include "fleet_store_fixture.hpp"
#include "skylink/statusPubSubTypes.h"

namespace skylink::netsvc::testing {
namespace {

class FleetStoreResumeTest : public FleetStoreTest {
 protected:
  // Flies every ticket the store made from kept commands, as the worker pool would, until
  // it makes no more.
  void fly_kept() {
    while (!kept_tickets.empty()) {
      const SegmentTicket ticket = kept_tickets.front();
      kept_tickets.erase(kept_tickets.begin());
      ASSERT_TRUE(store.complete_segment(ticket, fly(ticket)));
    }
  }

  std::vector<SegmentKpi> kpis_of(std::uint32_t id) {
    std::vector<SegmentKpi> kpis;
    for (const FleetEvent& event : publisher.take()) {
      if (const auto* kpi = std::get_if<SegmentKpi>(&event); kpi && kpi->uav_id == id) {
        kpis.push_back(*kpi);
      }
    }
    return kpis;
  }

  StatusRejected only_rejection() {
    const auto events = publisher.take();
    EXPECT_EQ(events.size(), 1u);
    return as<StatusRejected>(events.at(0));
  }
};

TEST_F(FleetStoreResumeTest, AHistoryThatCameFirstIsFlownAgainWritingOnlyTheLastKpi) {
  // The reference: UAV 2 (same seed) flown one command after the other's KPI.
  register_uav(2);
  std::vector<SegmentKpi> reference;
  for (std::uint32_t seg = 0; seg < 4; ++seg) {
    fly_segment(2, seg);
    const auto kpis = kpis_of(2);
    ASSERT_EQ(kpis.size(), 1u);
    reference.push_back(kpis[0]);
  }
  // UAV 1's history (segments 0-3) comes before its registration is admitted.
  for (std::uint32_t seg = 0; seg < 4; ++seg) {
    EXPECT_TRUE(std::holds_alternative<CommandKept>(command(1, seg, 1.0)));
  }
  register_uav(1);
  ASSERT_EQ(kept_tickets.size(), 1u);
  EXPECT_EQ(kept_tickets[0].segment_index, 0u);
  EXPECT_TRUE(kept_tickets[0].kept);
  publisher.take();  // the accepted status
  fly_kept();
  const auto kpis = kpis_of(1);
  ASSERT_EQ(kpis.size(), 1u);  // the agent had the KPIs of segments 0-2
  EXPECT_EQ(kpis[0].segment.index, 3u);
  EXPECT_EQ(kpis[0].segment.energy_J, reference[3].segment.energy_J);
  EXPECT_EQ(kpis[0].segment.end_position.x_m, reference[3].segment.end_position.x_m);
  EXPECT_EQ(kpis[0].next_v_hi_mps, reference[3].next_v_hi_mps);
  EXPECT_EQ(store.state_of(1), UavState::flying);
  // The flight goes on live from there.
  fly_segment(1, 4);
  EXPECT_EQ(kpis_of(1).size(), 1u);
  const ServiceStats s = stats();
  EXPECT_EQ(s.commands_replayed, 4u);
  EXPECT_EQ(s.kpis_superseded, 3u);
  EXPECT_EQ(s.dropped_total(), 0u);
}

TEST_F(FleetStoreResumeTest, CommandsForLaterSegmentsWaitForTheOneInFlight) {
  register_uav(1);
  publisher.take();
  const SegmentTicket first = accept(1, 0);
  EXPECT_TRUE(std::holds_alternative<CommandKept>(command(1, 2, 1.0)));
  EXPECT_TRUE(std::holds_alternative<CommandKept>(command(1, 1, 1.0)));  // kept in order
  EXPECT_EQ(dropped(command(1, 1, 1.0)), DropReason::wrong_segment);     // kept already
  EXPECT_EQ(dropped(command(1, 1, 1.0, intruder)), DropReason::wrong_writer);
  ASSERT_TRUE(store.complete_segment(first, fly(first)));
  ASSERT_EQ(kept_tickets.size(), 1u);
  EXPECT_EQ(kept_tickets[0].segment_index, 1u);
  fly_kept();
  const auto kpis = kpis_of(1);
  ASSERT_EQ(kpis.size(), 1u);
  EXPECT_EQ(kpis[0].segment.index, 2u);
}

TEST_F(FleetStoreResumeTest, AHistoryThatDoesNotStartAtSegmentZeroEndsTheFlight) {
  register_uav(1);
  publisher.take();
  EXPECT_EQ(dropped(command(1, 2, 1.0)), DropReason::wrong_segment);
  EXPECT_EQ(store.state_of(1), UavState::failed);
  const StatusRejected status = only_rejection();
  EXPECT_EQ(status.reason_code, msg::REASON_RESUME_CONFLICT);
  EXPECT_NE(status.reason.find("first command is for segment 2: the commands of segments 0 to "
                               "1 never came"),
            std::string::npos)
      << status.reason;
  EXPECT_NE(status.reason.find("segments flown: 0 of 6"), std::string::npos) << status.reason;
  EXPECT_EQ(stats().rejected(msg::REASON_RESUME_CONFLICT), 1u);
}

TEST_F(FleetStoreResumeTest, ACommandPastTheMissionsEndEndsTheFlight) {
  register_uav(1);
  fly_segment(1, 0);
  publisher.take();
  EXPECT_EQ(dropped(command(1, 6, 1.0)), DropReason::wrong_segment);
  EXPECT_EQ(store.state_of(1), UavState::failed);
  const StatusRejected status = only_rejection();
  EXPECT_EQ(status.reason_code, msg::REASON_RESUME_CONFLICT);
  EXPECT_NE(status.reason.find("a command for segment 6, past the mission's 6 segments; "
                               "segments flown: 1 of 6"),
            std::string::npos)
      << status.reason;
}

TEST_F(FleetStoreResumeTest, AKeptSpeedTheMissionCannotFlyEndsTheFlight) {
  EXPECT_TRUE(std::holds_alternative<CommandKept>(command(1, 0, 1.0)));
  EXPECT_TRUE(std::holds_alternative<CommandKept>(command(1, 1, 5.5)));  // not a speed of the set
  register_uav(1);
  publisher.take();
  ASSERT_EQ(kept_tickets.size(), 1u);
  const SegmentTicket first = kept_tickets[0];
  kept_tickets.clear();
  ASSERT_TRUE(store.complete_segment(first, fly(first)));
  EXPECT_TRUE(kept_tickets.empty());
  EXPECT_EQ(store.state_of(1), UavState::failed);
  const auto events = publisher.take();
  ASSERT_EQ(events.size(), 2u);  // the end of the flight, then segment 0's KPI
  const auto& status = as<StatusRejected>(events[0]);
  EXPECT_EQ(status.reason_code, msg::REASON_RESUME_CONFLICT);
  EXPECT_NE(
      status.reason.find("the kept command of segment 1 asks for 5.5 m/s: not a speed of the set"),
      std::string::npos)
      << status.reason;
  EXPECT_EQ(as<SegmentKpi>(events[1]).segment.index, 0u);
}

TEST_F(FleetStoreResumeTest, EarlyCommandsOfAnotherParticipantAreDroppedAtAdmission) {
  EXPECT_TRUE(std::holds_alternative<CommandKept>(command(1, 0, 1.0, intruder)));
  EXPECT_TRUE(std::holds_alternative<CommandKept>(command(1, 0, 1.0)));
  register_uav(1);
  ASSERT_EQ(kept_tickets.size(), 1u);
  EXPECT_TRUE(dds::same_participant(kept_tickets[0].owner, owner));
  EXPECT_EQ(stats().dropped(DropReason::wrong_writer), 1u);
}

TEST_F(FleetStoreResumeTest, EarlyCommandsWaitWhileRegistrationsArePending) {
  std::atomic<std::uint64_t> pending{1};
  store.set_registrations_pending(&pending);
  EXPECT_TRUE(std::holds_alternative<CommandKept>(command(1, 0, 1.0)));
  clock.advance(10s);
  store.expire_due(clock.now());
  EXPECT_EQ(stats().dropped(DropReason::unknown), 0u);  // a registration may be UAV 1's
  pending = 0;
  clock.advance(10s);
  store.expire_due(clock.now());
  EXPECT_EQ(stats().dropped(DropReason::unknown), 1u);
  register_uav(1);
  EXPECT_TRUE(kept_tickets.empty());  // dropped: the flight starts with its own command
}

TEST_F(FleetStoreResumeTest, WithoutResumeACommandForAnUnknownUavIsDroppedAtOnce) {
  StoreLimits limits;
  limits.max_uavs = 4;
  store.set_limits(limits);
  EXPECT_EQ(dropped(command(1, 0, 1.0)), DropReason::unknown);
}

TEST_F(FleetStoreResumeTest, EarlyCommandsAreBounded) {
  StoreLimits limits;
  limits.max_uavs = 4;
  limits.keep_early_commands = true;
  limits.max_early_commands = 3;
  limits.max_commands_ahead = 2;
  store.set_limits(limits);
  EXPECT_TRUE(std::holds_alternative<CommandKept>(command(1, 0, 1.0)));
  EXPECT_TRUE(std::holds_alternative<CommandKept>(command(1, 1, 1.0)));
  EXPECT_EQ(dropped(command(1, 2, 1.0)), DropReason::unknown);  // two per UAV
  EXPECT_TRUE(std::holds_alternative<CommandKept>(command(2, 0, 1.0)));
  EXPECT_EQ(dropped(command(3, 0, 1.0)), DropReason::unknown);  // three in all
}

}  // namespace
}  // namespace skylink::netsvc::testing
