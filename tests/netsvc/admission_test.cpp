// Admission as a pure function: every outcome, the order of the rules (docs/dds.md,
// "Registrations"), the reason codes and texts.
#include "admission.hpp"

#include <gtest/gtest.h>

#include <string>

#include "fleet_fakes.hpp"
#include "skylink/statusPubSubTypes.h"

namespace skylink::netsvc::testing {
namespace {

// A new uav_id, fields fine, room for more.
AdmissionFacts fresh() {
  AdmissionFacts facts;
  facts.accepting = true;
  facts.fields_ok = true;
  facts.live_count = 3;
  facts.max_uavs = 10;
  return facts;
}

AdmissionFacts existing(UavState state, bool same_owner, bool same_mission) {
  AdmissionFacts facts = fresh();
  facts.existing = state;
  facts.same_owner = same_owner;
  facts.same_mission = same_mission;
  return facts;
}

TEST(Admission, ANewUavIdIsANewMission) {
  EXPECT_EQ(decide_admission(fresh()), Admission::new_mission);
}

TEST(Admission, StoppingAnswersEverythingShuttingDown) {
  AdmissionFacts facts = existing(UavState::flying, true, true);
  facts.accepting = false;
  facts.fields_ok = false;
  EXPECT_EQ(decide_admission(facts), Admission::shutting_down);
}

// With an allocation, only the uav_id's identity may register it, whatever else holds; an
// unknown identity (a participant not discovered) is refused too.
TEST(Admission, AnIdOfAnotherIdentityIsNotAllocated) {
  AdmissionFacts facts = existing(UavState::flying, true, true);
  facts.allocation_applies = true;
  facts.identity = "fleet-a";
  facts.allocated_to = "fleet-a";
  EXPECT_EQ(decide_admission(facts), Admission::answer_again);
  facts.identity = "squatter";
  EXPECT_EQ(decide_admission(facts), Admission::not_allocated);
  EXPECT_EQ(admission_reason(Admission::not_allocated, 17, facts),
            "uav_id 17 is allocated to 'fleet-a', not to 'squatter' (service.uav_id_owners)");
  facts.identity = "";
  EXPECT_EQ(admission_reason(Admission::not_allocated, 17, facts),
            "uav_id 17 is allocated to 'fleet-a', not to an unknown participant "
            "(service.uav_id_owners)");
  facts.identity = "fleet-a";
  facts.allocated_to.reset();
  EXPECT_EQ(decide_admission(facts), Admission::not_allocated);
  EXPECT_EQ(admission_reason(Admission::not_allocated, 17, facts),
            "uav_id 17 is allocated to no identity, not to 'fleet-a' (service.uav_id_owners)");
  facts.allocation_applies = false;  // no allocation: first come, first served
  EXPECT_EQ(decide_admission(facts), Admission::answer_again);
  // Stopping still comes first.
  facts.allocation_applies = true;
  facts.accepting = false;
  EXPECT_EQ(decide_admission(facts), Admission::shutting_down);
  EXPECT_EQ(admission_reason_code(Admission::not_allocated), msg::REASON_NOT_ALLOCATED);
}

TEST(Admission, ALiveUavOfAnotherParticipantIsWrongWriter) {
  for (const UavState state : {UavState::registered, UavState::flying}) {
    AdmissionFacts facts = existing(state, false, true);
    facts.fields_ok = false;  // before the field check
    EXPECT_EQ(decide_admission(facts), Admission::wrong_writer) << state_name(state);
  }
  // Finished: anyone may register the uav_id again.
  for (const UavState state : {UavState::done, UavState::failed, UavState::expired}) {
    EXPECT_EQ(decide_admission(existing(state, false, false)), Admission::new_mission)
        << state_name(state);
  }
}

TEST(Admission, TheSameMissionIsAnsweredAgainWhileLiveOrDone) {
  for (const UavState state : {UavState::registered, UavState::flying, UavState::done}) {
    AdmissionFacts facts = existing(state, true, true);
    facts.fields_ok = false;  // before the field check
    facts.live_count = 10;    // and before capacity
    EXPECT_EQ(decide_admission(facts), Admission::answer_again) << state_name(state);
  }
  // Failed or expired: the same mission starts afresh.
  for (const UavState state : {UavState::failed, UavState::expired}) {
    EXPECT_EQ(decide_admission(existing(state, true, true)), Admission::new_mission)
        << state_name(state);
  }
}

TEST(Admission, ABadFieldIsInvalidBeforeConflictAndCapacity) {
  AdmissionFacts facts = existing(UavState::flying, true, false);
  facts.fields_ok = false;
  facts.live_count = 10;
  EXPECT_EQ(decide_admission(facts), Admission::invalid_field);
  AdmissionFacts unknown = fresh();
  unknown.fields_ok = false;
  EXPECT_EQ(decide_admission(unknown), Admission::invalid_field);
}

TEST(Admission, AnotherMissionForALiveUavConflicts) {
  AdmissionFacts facts = existing(UavState::registered, true, false);
  facts.live_count = 10;  // before capacity
  EXPECT_EQ(decide_admission(facts), Admission::conflicting);
  EXPECT_EQ(decide_admission(existing(UavState::done, true, false)), Admission::new_mission);
}

TEST(Admission, CapacityCountsLiveUavs) {
  AdmissionFacts facts = fresh();
  facts.live_count = 9;
  EXPECT_EQ(decide_admission(facts), Admission::new_mission);
  facts.live_count = 10;
  EXPECT_EQ(decide_admission(facts), Admission::capacity);
  AdmissionFacts over_finished = existing(UavState::done, true, false);
  over_finished.live_count = 10;
  EXPECT_EQ(decide_admission(over_finished), Admission::capacity);
}

// One participant cannot take the whole capacity: its quota comes after the fleet's capacity.
TEST(Admission, AParticipantHoldsAtMostItsQuota) {
  AdmissionFacts facts = fresh();
  facts.max_uavs_per_participant = 3;
  facts.participant_live_count = 2;
  EXPECT_EQ(decide_admission(facts), Admission::new_mission);
  facts.participant_live_count = 3;
  EXPECT_EQ(decide_admission(facts), Admission::participant_quota);
  facts.max_uavs_per_participant = 0;  // no quota
  EXPECT_EQ(decide_admission(facts), Admission::new_mission);
  // Its own identical registration is still answered again.
  AdmissionFacts again = existing(UavState::flying, true, true);
  again.max_uavs_per_participant = 1;
  again.participant_live_count = 1;
  EXPECT_EQ(decide_admission(again), Admission::answer_again);
}

TEST(Admission, TheLiveMissionsTogetherStayWithinTheirPathVertices) {
  AdmissionFacts facts = fresh();
  facts.max_live_path_vertices = 1000;
  facts.live_path_vertices = 600;
  facts.path_vertices = 400;
  EXPECT_EQ(decide_admission(facts), Admission::new_mission);
  facts.path_vertices = 401;
  EXPECT_EQ(decide_admission(facts), Admission::fleet_cost);
  facts.max_live_path_vertices = 0;  // no bound
  EXPECT_EQ(decide_admission(facts), Admission::new_mission);
}

TEST(Admission, ReasonCodes) {
  EXPECT_EQ(admission_reason_code(Admission::shutting_down), msg::REASON_SHUTTING_DOWN);
  EXPECT_EQ(admission_reason_code(Admission::wrong_writer), msg::REASON_WRONG_WRITER);
  EXPECT_EQ(admission_reason_code(Admission::invalid_field), msg::REASON_INVALID_FIELD);
  EXPECT_EQ(admission_reason_code(Admission::conflicting), msg::REASON_CONFLICTING_REREGISTRATION);
  EXPECT_EQ(admission_reason_code(Admission::capacity), msg::REASON_CAPACITY);
  EXPECT_EQ(admission_reason_code(Admission::participant_quota), msg::REASON_CAPACITY);
  EXPECT_EQ(admission_reason_code(Admission::fleet_cost), msg::REASON_CAPACITY);
  EXPECT_EQ(admission_reason_code(Admission::answer_again), msg::REASON_OK);
  EXPECT_EQ(admission_reason_code(Admission::new_mission), msg::REASON_OK);
}

TEST(Admission, ReasonTextsNameWhatDecided) {
  AdmissionFacts facts = existing(UavState::flying, false, false);
  facts.owner = writer_guid(7);
  facts.next_segment = 4;
  facts.max_uavs = 25;
  EXPECT_EQ(admission_reason(Admission::shutting_down, 3, facts), "the service is shutting down");
  const std::string wrong = admission_reason(Admission::wrong_writer, 3, facts);
  EXPECT_EQ(wrong.rfind("uav_id 3 is flown by another participant (", 0), 0u) << wrong;
  EXPECT_EQ(admission_reason(Admission::conflicting, 3, facts),
            "uav_id 3 flies another mission that is not finished (flying, next segment 4)");
  EXPECT_EQ(admission_reason(Admission::capacity, 3, facts),
            "the service flies its maximum of 25 UAVs (service.max_uavs)");
  facts.max_uavs_per_participant = 5;
  facts.participant_live_count = 5;
  const std::string quota = admission_reason(Admission::participant_quota, 3, facts);
  EXPECT_NE(quota.find("flies 5 UAVs, its quota of 5 (service.max_uavs_per_participant)"),
            std::string::npos)
      << quota;
  facts.path_vertices = 70;
  facts.live_path_vertices = 950;
  facts.max_live_path_vertices = 1000;
  EXPECT_EQ(admission_reason(Admission::fleet_cost, 3, facts),
            "uav_id 3 needs 70 path vertices; the live missions hold 950 of at most 1000 "
            "(service.max_live_path_vertices)");
}

}  // namespace
}  // namespace skylink::netsvc::testing
