// The fleet store against a recording publisher and a clock advanced by hand: the state
// machine REGISTERED -> FLYING -> DONE / FAILED / EXPIRED driven by core's flown segments,
// the command rules, the answers to registrations, expiry and linger disposal from the
// deadline queue, and the order of the events of one UAV.
#include "fleet_store.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include "fleet_store_fixture.hpp"
#include "skylink/dds/kpi_translation.hpp"
#include "skylink/statusPubSubTypes.h"

namespace skylink::netsvc::testing {
namespace {

using namespace std::chrono_literals;

TEST_F(FleetStoreTest, FliesRegisteredThroughFlyingToDone) {
  register_uav(5);
  EXPECT_EQ(store.state_of(5), UavState::registered);
  auto events = publisher.take();
  ASSERT_EQ(events.size(), 1u);
  const auto& accepted = as<StatusAccepted>(events[0]);
  EXPECT_EQ(accepted.uav_id, 5u);
  EXPECT_EQ(accepted.segments, 6u);
  EXPECT_EQ(accepted.v_min_mps, 1.0);
  EXPECT_EQ(accepted.v_max_mps, 20.0);
  EXPECT_EQ(accepted.v_step_mps, 1.0);

  for (std::uint32_t seg = 0; seg < 6; ++seg) {
    const SegmentTicket ticket = accept(5, seg);
    EXPECT_EQ(ticket.arm, 0u);
    FlownSegment flown = fly(ticket);
    const SegmentResult expected = flown.segment;
    const dds::NextSpeedRange next =
        dds::next_speed_range(ticket.mission->plan().speeds_mps, flown.next_feasible_arms);
    ASSERT_TRUE(store.complete_segment(ticket, std::move(flown)));
    events = publisher.take();
    ASSERT_EQ(events.size(), 1u) << "seg " << seg;
    const auto& kpi = as<SegmentKpi>(events[0]);
    EXPECT_EQ(kpi.uav_id, 5u);
    EXPECT_EQ(kpi.segment.index, seg);
    EXPECT_EQ(kpi.segment.energy_J, expected.energy_J);
    EXPECT_EQ(kpi.segment.done, seg == 5);
    EXPECT_EQ(kpi.altitude_m, ticket.mission->plan().altitude_m);
    EXPECT_EQ(kpi.next_v_lo_mps, next.v_lo_mps);
    EXPECT_EQ(kpi.next_v_hi_mps, next.v_hi_mps);
    EXPECT_EQ(store.state_of(5), seg == 5 ? UavState::done : UavState::flying);
  }
  EXPECT_EQ(dropped(command(5, 6, 1.0)), DropReason::done);
  const ServiceStats s = stats();
  EXPECT_EQ(s.kpis_published, 6u);
  EXPECT_EQ(s.commands_accepted, 6u);
  EXPECT_EQ(s.registrations_accepted, 1u);
  EXPECT_EQ(s.missions_done, 1u);
  EXPECT_EQ(s.in(UavState::done), 1u);
  EXPECT_EQ(s.in(UavState::flying), 0u);
}

TEST_F(FleetStoreTest, OneSegmentInFlightPerUav) {
  register_uav(1);
  const SegmentTicket ticket = accept(1, 0);
  EXPECT_EQ(dropped(command(1, 0, 1.0)), DropReason::wrong_segment);  // in flight
  ASSERT_TRUE(store.complete_segment(ticket, fly(ticket)));
  EXPECT_EQ(dropped(command(1, 0, 1.0)), DropReason::wrong_segment);  // flown already
  EXPECT_EQ(dropped(command(1, 3, 1.0)), DropReason::wrong_segment);  // not the next one
  accept(1, 1);
  EXPECT_EQ(stats().dropped(DropReason::wrong_segment), 3u);
  EXPECT_EQ(store.state_of(1), UavState::flying);
  EXPECT_TRUE(kept_tickets.empty());
}

TEST_F(FleetStoreTest, CommandsAreCheckedAgainstTheRecordAndTheFeasibleArms) {
  register_uav(1);
  // A uav_id with no record: kept for its registration (resume), then dropped.
  EXPECT_TRUE(std::holds_alternative<CommandKept>(command(99, 0, 1.0)));
  EXPECT_EQ(dropped(command(1, 0, 1.0, intruder)), DropReason::wrong_writer);
  EXPECT_EQ(dropped(command(1, 0, 5.5)), DropReason::bad_speed);  // not in the set
  EXPECT_EQ(dropped(command(1, 0, std::numeric_limits<double>::quiet_NaN())),
            DropReason::bad_speed);
  EXPECT_EQ(dropped(command(1, 0, 1.0 + 1e-6)), DropReason::bad_speed);  // not clamped
  // Another DataWriter of the owner's participant may command (the agent's command writer).
  const SegmentTicket ticket =
      std::get<SegmentTicket>(command(1, 0, 1.0 + 1e-10, writer_guid(1, 9)));
  // The next segment's feasible arms are core's, whatever they are: here arms 0..2.
  FlownSegment flown = fly(ticket);
  flown.next_feasible_arms = {0, 1, 2};
  ASSERT_TRUE(store.complete_segment(ticket, std::move(flown)));
  EXPECT_EQ(dropped(command(1, 1, 4.0)), DropReason::bad_speed);  // arm 3
  accept(1, 1, 3.0);
  store.set_accepting(false);
  EXPECT_EQ(dropped(command(1, 2, 1.0)), DropReason::shutting_down);
  clock.advance(10s);  // StoreLimits::early_hold
  store.expire_due(clock.now());
  const ServiceStats s = stats();
  EXPECT_EQ(s.dropped(DropReason::unknown), 1u);
  EXPECT_EQ(s.dropped(DropReason::wrong_writer), 1u);
  EXPECT_EQ(s.dropped(DropReason::bad_speed), 4u);
  EXPECT_EQ(s.dropped(DropReason::shutting_down), 1u);
  EXPECT_EQ(s.commands_accepted, 2u);
}

TEST_F(FleetStoreTest, AFailedSegmentFailsTheUav) {
  register_uav(3);
  publisher.take();
  const SegmentTicket ticket = accept(3, 0);
  store.fail_segment(ticket, "boom");
  EXPECT_EQ(store.state_of(3), UavState::failed);
  const auto events = publisher.take();
  ASSERT_EQ(events.size(), 1u);
  const auto& status = as<StatusRejected>(events[0]);
  EXPECT_EQ(status.reason_code, msg::REASON_INTERNAL_ERROR);
  EXPECT_EQ(status.reason, "segment 0 failed: boom");
  EXPECT_EQ(dropped(command(3, 0, 1.0)), DropReason::done);
  EXPECT_FALSE(store.complete_segment(ticket, fly(ticket)));  // the ticket is spent
  const ServiceStats s = stats();
  EXPECT_EQ(s.missions_failed, 1u);
  EXPECT_EQ(s.rejected(msg::REASON_INTERNAL_ERROR), 1u);
}

TEST_F(FleetStoreTest, ASilentUavExpiresAtTheDeadline) {
  register_uav(7);
  publisher.take();
  clock.advance(10s - 1ns);
  store.expire_due(clock.now());
  EXPECT_EQ(store.state_of(7), UavState::registered);
  EXPECT_TRUE(publisher.events.empty());
  clock.advance(1ns);
  store.expire_due(clock.now());
  EXPECT_EQ(store.state_of(7), UavState::expired);
  const auto events = publisher.take();
  ASSERT_EQ(events.size(), 1u);  // no KPI was written: no KPI instance to dispose
  const auto& status = as<StatusRejected>(events[0]);
  EXPECT_EQ(status.reason_code, msg::REASON_EXPIRED);
  EXPECT_EQ(status.reason,
            "no valid command for segment 0 within 10 s (service.command_deadline_s)");
  EXPECT_EQ(dropped(command(7, 0, 1.0)), DropReason::done);
  const ServiceStats s = stats();
  EXPECT_EQ(s.missions_expired, 1u);
  EXPECT_EQ(s.rejected(msg::REASON_EXPIRED), 1u);
  EXPECT_EQ(s.in(UavState::expired), 1u);
}

TEST_F(FleetStoreTest, ActivityPushesTheDeadlineBack) {
  register_uav(8);
  clock.advance(6s);
  fly_segment(8, 0);
  publisher.take();
  clock.advance(4s);  // 10 s after the registration, 4 s after the KPI
  store.expire_due(clock.now());
  EXPECT_EQ(store.state_of(8), UavState::flying);
  clock.advance(6s - 1ns);
  store.expire_due(clock.now());
  EXPECT_EQ(store.state_of(8), UavState::flying);
  clock.advance(1ns);  // 10 s after the KPI
  store.expire_due(clock.now());
  EXPECT_EQ(store.state_of(8), UavState::expired);
  const auto events = publisher.take();
  ASSERT_EQ(events.size(), 2u);
  EXPECT_NE(as<StatusRejected>(events[0]).reason.find("segment 1"), std::string::npos);
  EXPECT_EQ(as<KpiDisposed>(events[1]).uav_id, 8u);  // after the status
}

TEST_F(FleetStoreTest, AnAnswerAgainIsActivityToo) {
  register_uav(8);
  clock.advance(9s);
  EXPECT_EQ(store.answer(request(8, owner, true)), Admission::answer_again);
  clock.advance(9s);
  store.expire_due(clock.now());
  EXPECT_EQ(store.state_of(8), UavState::registered);
  clock.advance(1s);
  store.expire_due(clock.now());
  EXPECT_EQ(store.state_of(8), UavState::expired);
}

TEST_F(FleetStoreTest, AUavInFlightDoesNotExpire) {
  register_uav(2);
  clock.advance(1s);
  const SegmentTicket ticket = accept(2, 0);  // e.g. a realtime segment, or a held KPI
  clock.advance(60s);
  store.expire_due(clock.now());
  EXPECT_EQ(store.state_of(2), UavState::registered);
  ASSERT_TRUE(store.complete_segment(ticket, fly(ticket)));
  clock.advance(10s - 1ns);
  store.expire_due(clock.now());
  EXPECT_EQ(store.state_of(2), UavState::flying);
  clock.advance(1ns);
  store.expire_due(clock.now());
  EXPECT_EQ(store.state_of(2), UavState::expired);
}

TEST_F(FleetStoreTest, FinishedUavsAreDisposedAfterTheLinger) {
  register_uav(4);
  for (std::uint32_t seg = 0; seg < 6; ++seg) fly_segment(4, seg);
  register_uav(6);
  clock.advance(10s);
  store.expire_due(clock.now());  // 6 expires; 4 is done and lingering since 10 s ago
  EXPECT_EQ(store.state_of(4), std::nullopt);
  EXPECT_EQ(store.state_of(6), UavState::expired);
  auto events = publisher.take();
  ASSERT_GE(events.size(), 3u);
  // 4's KPI and status instances, in this order, after its last KPI.
  EXPECT_EQ(as<KpiDisposed>(events[events.size() - 3]).uav_id, 4u);
  EXPECT_EQ(as<StatusDisposed>(events[events.size() - 2]).uav_id, 4u);
  EXPECT_EQ(as<StatusRejected>(events.back()).uav_id, 6u);
  clock.advance(5s - 1ns);
  store.expire_due(clock.now());
  EXPECT_EQ(store.state_of(6), UavState::expired);
  clock.advance(1ns);
  store.expire_due(clock.now());
  EXPECT_EQ(store.state_of(6), std::nullopt);
  events = publisher.take();
  ASSERT_EQ(events.size(), 1u);  // its KPI instance was never written
  EXPECT_EQ(as<StatusDisposed>(events[0]).uav_id, 6u);
  const ServiceStats s = stats();
  EXPECT_EQ(s.in(UavState::done) + s.in(UavState::expired), 0u);
  EXPECT_EQ(s.missions_done, 1u);
  EXPECT_EQ(s.missions_expired, 1u);
}

TEST_F(FleetStoreTest, RejectionsWithoutARecordAreDisposedAfterTheLinger) {
  RegistrationRequest bad = request(9, owner);
  bad.fields_ok = false;
  bad.field_errors = "registration.altitude_m: got 20, allowed (22.5, 300]";
  EXPECT_EQ(store.answer(bad), Admission::invalid_field);
  auto events = publisher.take();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(as<StatusRejected>(events[0]).reason_code, msg::REASON_INVALID_FIELD);
  EXPECT_EQ(as<StatusRejected>(events[0]).reason, bad.field_errors);
  clock.advance(3s);
  EXPECT_EQ(store.answer(bad), Admission::invalid_field);  // moves the disposal on
  publisher.take();
  clock.advance(2s);
  store.expire_due(clock.now());
  EXPECT_TRUE(publisher.events.empty());
  clock.advance(3s);
  store.expire_due(clock.now());
  events = publisher.take();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(as<StatusDisposed>(events[0]).uav_id, 9u);
  EXPECT_EQ(stats().rejected(msg::REASON_INVALID_FIELD), 2u);

  // Admitted after a rejection: the status instance is the UAV's now, and stays.
  EXPECT_EQ(store.answer(bad), Admission::invalid_field);
  register_uav(9);
  clock.advance(5s);
  store.expire_due(clock.now());
  for (const FleetEvent& event : publisher.take()) {
    EXPECT_FALSE(std::holds_alternative<StatusDisposed>(event));
  }
}

TEST_F(FleetStoreTest, AnswersToRegistrations) {
  register_uav(1);
  publisher.take();
  // Another participant, a live UAV.
  EXPECT_EQ(store.answer(request(1, intruder, true)), Admission::wrong_writer);
  // The same mission again: the same accepted status.
  EXPECT_EQ(store.answer(request(1, writer_guid(1, 5), true)), Admission::answer_again);
  // Another mission while live.
  EXPECT_EQ(store.answer(request(1, owner, false)), Admission::conflicting);
  auto events = publisher.take();
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(as<StatusRejected>(events[0]).reason_code, msg::REASON_WRONG_WRITER);
  EXPECT_EQ(as<StatusAccepted>(events[1]).segments, 6u);
  EXPECT_EQ(as<StatusRejected>(events[2]).reason_code, msg::REASON_CONFLICTING_REREGISTRATION);
  EXPECT_EQ(as<StatusRejected>(events[2]).reason,
            "uav_id 1 flies another mission that is not finished (registered, next segment 0)");
  // Capacity: 4 live UAVs.
  for (std::uint32_t id = 2; id <= 4; ++id) register_uav(id);
  EXPECT_EQ(store.answer(request(5, owner)), Admission::capacity);
  store.set_accepting(false);
  EXPECT_EQ(store.answer(request(6, owner)), Admission::shutting_down);
  events = publisher.take();
  ASSERT_EQ(events.size(), 5u);
  EXPECT_EQ(as<StatusRejected>(events[3]).reason,
            "the service flies its maximum of 4 UAVs (service.max_uavs)");
  EXPECT_EQ(as<StatusRejected>(events[4]).reason_code, msg::REASON_SHUTTING_DOWN);
  const ServiceStats s = stats();
  EXPECT_EQ(s.registrations_accepted, 4u);
  EXPECT_EQ(s.registrations_answered_again, 1u);
  EXPECT_EQ(s.rejected(msg::REASON_CAPACITY), 1u);
}

// Each answer goes to the instance of the registration it answers (status.idl): the owner's
// acceptance and an intruder's rejection of the same uav_id are two instances, and only the
// intruder's (loose) one is disposed after the linger.
TEST_F(FleetStoreTest, StatusesNameTheRegistrationTheyAnswer) {
  register_uav(1);
  EXPECT_EQ(store.answer(request(1, intruder, true)), Admission::wrong_writer);
  auto events = publisher.take();
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(as<StatusAccepted>(events[0]).registration_writer, owner);
  EXPECT_EQ(as<StatusRejected>(events[1]).registration_writer, intruder);
  clock.advance(5s);
  store.expire_due(clock.now());
  events = publisher.take();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(as<StatusDisposed>(events[0]).uav_id, 1u);
  EXPECT_EQ(as<StatusDisposed>(events[0]).registration_writer, intruder);
  // The owner's flight ends on its own instance.
  clock.advance(10s);
  store.expire_due(clock.now());
  events = publisher.take();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(as<StatusRejected>(events[0]).reason_code, msg::REASON_EXPIRED);
  EXPECT_EQ(as<StatusRejected>(events[0]).registration_writer, owner);
  clock.advance(5s);
  store.expire_due(clock.now());
  events = publisher.take();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(as<StatusDisposed>(events[0]).registration_writer, owner);
}

TEST_F(FleetStoreTest, AParticipantQuotaLeavesRoomForOthers) {
  StoreLimits limits;
  limits.max_uavs = 4;
  limits.max_uavs_per_participant = 2;
  store.set_limits(limits);
  register_uav(1);
  register_uav(2);
  EXPECT_EQ(store.answer(request(3, writer_guid(1, 7))), Admission::participant_quota);
  register_uav(3, intruder);  // another participant still flies
  for (std::uint32_t seg = 0; seg < 6; ++seg) fly_segment(1, seg);  // 1 done: room again
  register_uav(4);
  EXPECT_EQ(stats().rejected(msg::REASON_CAPACITY), 1u);
}

// A participant holds at most max_loose_answers_per_participant answers to rejected
// registrations: the next are counted and not written, until the linger frees room; others
// are still answered.
TEST_F(FleetStoreTest, AParticipantHoldsABoundedNumberOfAnswers) {
  StoreLimits limits;
  limits.max_uavs = 4;
  limits.linger = 5s;
  limits.max_loose_answers_per_participant = 2;
  store.set_limits(limits);
  const auto bad = [&](std::uint32_t id, const dds::WriterGuid& writer) {
    RegistrationRequest r = request(id, writer);
    r.fields_ok = false;
    r.field_errors = "registration.altitude_m: got 1, allowed (22.5, 300]";
    return store.answer(r);
  };
  bad(10, intruder);
  bad(11, writer_guid(2, 9));  // another writer of the same participant
  bad(10, intruder);           // the same instance again: no new one
  EXPECT_EQ(publisher.take().size(), 3u);
  bad(12, intruder);  // a third instance: withheld
  EXPECT_TRUE(publisher.take().empty());
  ServiceStats s = stats();
  EXPECT_EQ(s.answers_withheld, 1u);
  EXPECT_EQ(s.rejected(msg::REASON_INVALID_FIELD), 4u);
  bad(13, owner);  // another participant is still answered
  EXPECT_EQ(publisher.take().size(), 1u);
  register_uav(1);  // and admitted
  clock.advance(5s);
  store.expire_due(clock.now());
  publisher.take();
  bad(12, intruder);  // the linger freed room
  EXPECT_EQ(publisher.take().size(), 1u);
  EXPECT_EQ(stats().answers_withheld, 1u);
}

TEST_F(FleetStoreTest, TheLiveMissionsShareABoundOfPathVertices) {
  StoreLimits limits;
  limits.max_uavs = 4;
  limits.max_live_path_vertices = 100;
  store.set_limits(limits);
  RegistrationRequest big = request(1, owner);
  big.path_vertices = 60;
  ASSERT_EQ(store.answer(big), Admission::new_mission);
  store.admit(big, prepared_mission(1));
  RegistrationRequest second = request(2, intruder);
  second.path_vertices = 41;
  EXPECT_EQ(store.answer(second), Admission::fleet_cost);
  second.path_vertices = 40;
  EXPECT_EQ(store.answer(second), Admission::new_mission);
  // A finished mission gives its samples back.
  clock.advance(10s);
  store.expire_due(clock.now());
  second.path_vertices = 100;
  EXPECT_EQ(store.answer(second), Admission::new_mission);
}

TEST_F(FleetStoreTest, ANewMissionReplacesAFinishedOne) {
  register_uav(1);
  fly_segment(1, 0);
  clock.advance(10s);
  store.expire_due(clock.now());  // expired at t = 10 s: its linger ends at 15 s
  clock.advance(1s);
  register_uav(1, intruder, 2);  // anyone may take a finished uav_id
  EXPECT_EQ(store.state_of(1), UavState::registered);
  publisher.take();
  clock.advance(4s);  // the old record's linger ends: it is not this one's
  store.expire_due(clock.now());
  EXPECT_TRUE(publisher.events.empty());
  EXPECT_EQ(store.state_of(1), UavState::registered);
  EXPECT_EQ(dropped(command(1, 0, 1.0, owner)), DropReason::wrong_writer);
  EXPECT_TRUE(std::holds_alternative<SegmentTicket>(command(1, 0, 1.0, intruder)));  // seg 0
  EXPECT_EQ(stats().in(UavState::expired), 0u);
  EXPECT_EQ(stats().in(UavState::registered), 1u);
}

TEST_F(FleetStoreTest, TheRecordMovesOnBeforeItsKpiIsWritten) {
  register_uav(1);
  // The agent's next command arrives while the KPI is being written (no store lock is held):
  // it is accepted, flown and completed; its KPI goes out after the first one.
  std::vector<std::uint32_t> accepted_inside;
  publisher.on_publish = [&](const FleetEvent& event) {
    const auto* kpi = std::get_if<SegmentKpi>(&event);
    if (kpi == nullptr || kpi->segment.index != 0) return;
    FleetStore::CommandOutcome next = command(1, 1, 1.0);
    ASSERT_TRUE(std::holds_alternative<SegmentTicket>(next));
    const SegmentTicket& ticket = std::get<SegmentTicket>(next);
    accepted_inside.push_back(ticket.segment_index);
    EXPECT_TRUE(store.complete_segment(ticket, fly(ticket)));
  };
  fly_segment(1, 0);
  EXPECT_EQ(accepted_inside, std::vector<std::uint32_t>{1});
  const auto events = publisher.take();
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(as<SegmentKpi>(events[1]).segment.index, 0u);
  EXPECT_EQ(as<SegmentKpi>(events[2]).segment.index, 1u);
}

TEST_F(FleetStoreTest, DisposeAllForgetsEveryUav) {
  register_uav(1);
  fly_segment(1, 0);
  register_uav(2);
  RegistrationRequest bad = request(3, owner);
  bad.fields_ok = false;
  store.answer(bad);
  publisher.take();
  store.dispose_all();
  std::vector<std::uint32_t> status_disposed;
  std::vector<std::uint32_t> kpi_disposed;
  for (const FleetEvent& event : publisher.take()) {
    if (const auto* e = std::get_if<StatusDisposed>(&event)) status_disposed.push_back(e->uav_id);
    if (const auto* e = std::get_if<KpiDisposed>(&event)) kpi_disposed.push_back(e->uav_id);
  }
  EXPECT_EQ(status_disposed, (std::vector<std::uint32_t>{1, 2, 3}));
  EXPECT_EQ(kpi_disposed, std::vector<std::uint32_t>{1});
  EXPECT_EQ(store.state_of(1), std::nullopt);
  EXPECT_EQ(stats().in(UavState::registered) + stats().in(UavState::flying), 0u);
}

TEST_F(FleetStoreTest, WaitIdleWaitsForTheSegmentsInFlight) {
  register_uav(1);
  EXPECT_TRUE(store.wait_idle(std::chrono::steady_clock::now()));
  const SegmentTicket ticket = accept(1, 0);
  EXPECT_FALSE(store.wait_idle(std::chrono::steady_clock::now()));
  ASSERT_TRUE(store.complete_segment(ticket, fly(ticket)));
  EXPECT_TRUE(store.wait_idle(std::chrono::steady_clock::now()));
}

}  // namespace
}  // namespace skylink::netsvc::testing
