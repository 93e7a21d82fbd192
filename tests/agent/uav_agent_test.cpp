// The learner alone, driven by a core Mission as a service would drive it (no DDS): its arms,
// rewards and nbar_H equal core's run_mission bit for bit, and it fails on protocol breaks.
#include "skylink/agent/uav_agent.hpp"

#include <gtest/gtest.h>

#include "agent_test_support.hpp"
#include "eventful_a3.hpp"
#include "fake_service.hpp"
#include "skylink/agent/dds_translation.hpp"
#include "skylink/mission/mission_world.hpp"

namespace skylink::agent {
namespace {

using testing::make_link_kpi;
using testing::reference_run;
using testing::small_scenario;

msg::RegistrationStatus accepted(const Scenario& s) {
  msg::RegistrationStatus st;
  st.accepted(true);
  st.segments(static_cast<std::uint32_t>(s.mission.segments));
  st.v_min_mps(s.uav.v_min_mps);
  st.v_max_mps(s.uav.v_max_mps);
  st.v_step_mps(s.uav.v_step_mps);
  return st;
}

msg::RegistrationStatus rejected(std::uint16_t reason_code, const std::string& reason = "") {
  msg::RegistrationStatus st;
  st.accepted(false);
  st.reason_code(reason_code);
  st.reason(reason);
  return st;
}

// Flies the agent's mission segment by segment with core's Mission, the KPI going through the
// DDS sample and back as it would over the wire.
void fly(UavAgent& agent, Mission& mission, LinkSampler& sampler, const Scenario& s) {
  std::optional<SpeedChoice> command = agent.on_status(accepted(s));
  ASSERT_TRUE(command.has_value());
  while (true) {
    ASSERT_EQ(command->segment_index, mission.next_segment());
    const SegmentResult r = mission.fly_segment(command->arm, sampler);
    const KpiOutcome outcome = agent.on_kpi(make_link_kpi(agent.uav_id(), r, mission));
    if (outcome == KpiOutcome::done) return;
    ASSERT_EQ(outcome, KpiOutcome::command) << agent.failure().reason;
    command = agent.next_command();
  }
}

class LearnerEquivalence : public ::testing::TestWithParam<std::string> {};

TEST_P(LearnerEquivalence, ArmsRewardsAndSummaryEqualRunMission) {
  const Scenario scenario = small_scenario();
  const AgentProfile profile = make_agent_profile(scenario, parse_policy_spec(GetParam()));
  const MissionWorld world(scenario);
  for (const std::uint64_t seed : {1ULL, 2ULL, 3ULL, 0x9e3779b97f4a7c15ULL}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    UavAgent agent(17, seed, profile);
    Mission mission = world.make_mission(seed);
    auto sampler = world.make_exact_sampler();
    fly(agent, mission, *sampler, scenario);
    ASSERT_EQ(agent.state(), UavState::done);

    const MissionRun ref = reference_run(scenario, GetParam(), seed);
    const MissionRun& run = agent.run();
    ASSERT_EQ(run.segments.size(), ref.segments.size());
    for (std::size_t k = 0; k < ref.segments.size(); ++k) {
      SCOPED_TRACE("segment " + std::to_string(k));
      EXPECT_EQ(run.segments[k].arm, ref.segments[k].arm);
      EXPECT_EQ(run.segments[k].speed_mps, ref.segments[k].speed_mps);
      EXPECT_EQ(run.segments[k].entry_speed_mps, ref.segments[k].entry_speed_mps);
      EXPECT_EQ(run.segments[k].start_time_s, ref.segments[k].start_time_s);
      EXPECT_EQ(run.rewards[k], ref.rewards[k]);
      EXPECT_EQ(run.mean_handovers[k], ref.mean_handovers[k]);
      EXPECT_EQ(run.segments[k].ho_total, ref.segments[k].ho_total);
    }
    EXPECT_EQ(run.summary.travel_time_s, ref.summary.travel_time_s);
    EXPECT_EQ(run.summary.energy_J, ref.summary.energy_J);
    EXPECT_EQ(run.summary.mean_power_W, ref.summary.mean_power_W);
    EXPECT_EQ(run.summary.handovers, ref.summary.handovers);
    EXPECT_EQ(run.summary.ho_rate_per_s, ref.summary.ho_rate_per_s);
    EXPECT_EQ(run.summary.distance_m, ref.summary.distance_m);
    // T_D is rebuilt from rho_D * duration (the KPI carries no T_D): equal to a few ulps.
    EXPECT_DOUBLE_EQ(run.summary.disconnected_s, ref.summary.disconnected_s);
    EXPECT_EQ(run.seed, seed);
    EXPECT_EQ(run.policy, GetParam());
  }
}

// Under the a3 handover model the KPI carries the segment's handover failures, radio link
// failures, ping-pongs and interruption time; the agent's run and summary hold them as core's
// run_mission does. The model is tuned to have every kind of event on this short mission.
TEST(LearnerA3, HandoverEventsReachTheAgentsRunAndSummary) {
  const Scenario scenario = test::with_eventful_a3(small_scenario());
  const AgentProfile profile = make_agent_profile(scenario, parse_policy_spec("ucb"));
  const MissionWorld world(scenario);
  const std::uint64_t seed = 4;
  UavAgent agent(17, seed, profile);
  Mission mission = world.make_mission(seed);
  auto sampler = world.make_exact_sampler();
  fly(agent, mission, *sampler, scenario);
  ASSERT_EQ(agent.state(), UavState::done);

  const MissionRun ref = reference_run(scenario, "ucb", seed);
  const MissionRun& run = agent.run();
  ASSERT_EQ(run.segments.size(), ref.segments.size());
  for (std::size_t k = 0; k < ref.segments.size(); ++k) {
    SCOPED_TRACE("segment " + std::to_string(k));
    EXPECT_EQ(run.segments[k].ho_failures, ref.segments[k].ho_failures);
    EXPECT_EQ(run.segments[k].rlf_count, ref.segments[k].rlf_count);
    EXPECT_EQ(run.segments[k].ping_pongs, ref.segments[k].ping_pongs);
    EXPECT_EQ(run.segments[k].interruption_s, ref.segments[k].interruption_s);
  }
  EXPECT_GT(ref.summary.ho_failures + ref.summary.rlfs, 0u) << "no event: the test proves nothing";
  EXPECT_GT(ref.summary.ping_pongs, 0u) << "no ping-pong: the test proves nothing";
  EXPECT_EQ(run.summary.ho_failures, ref.summary.ho_failures);
  EXPECT_EQ(run.summary.rlfs, ref.summary.rlfs);
  EXPECT_EQ(run.summary.ping_pongs, ref.summary.ping_pongs);
  EXPECT_EQ(run.summary.interruption_s, ref.summary.interruption_s);
}

INSTANTIATE_TEST_SUITE_P(AllPolicies, LearnerEquivalence,
                         ::testing::Values("ucb", "random", "fixed:7", "swucb", "ducb", "thompson"),
                         [](const auto& param_info) {
                           std::string name = param_info.param;
                           for (char& c : name) {
                             if (c == ':') c = '_';
                           }
                           return name;
                         });

class LearnerProtocol : public ::testing::Test {
 protected:
  Scenario scenario = small_scenario();
  AgentProfile profile = make_agent_profile(scenario, parse_policy_spec("ucb"));
  UavAgent agent{5, 42, profile};

  // A KPI for the commanded segment with a range that admits every speed.
  msg::LinkKpi kpi_for_command() const {
    msg::LinkKpi k;
    k.uav_id(agent.uav_id());
    k.segment_index(agent.next_command()->segment_index);
    k.duration_s(10.0);
    k.distance_m(50.0);
    k.mean_power_W(160.0);
    k.energy_J(1600.0);
    k.next_v_lo_mps(1.0);
    k.next_v_hi_mps(30.0);
    return k;
  }
};

TEST_F(LearnerProtocol, RejectedStatusFailsWithTheServicesReason) {
  const std::string reason = "registration.altitude_m = 400, allowed (22.5, 300]";
  EXPECT_FALSE(agent.on_status(rejected(1, reason)).has_value());
  EXPECT_EQ(agent.state(), UavState::failed);
  EXPECT_EQ(agent.failure().kind, FailureKind::rejected);
  EXPECT_EQ(agent.failure().reason_code, 1);
  EXPECT_EQ(agent.failure().reason, reason);
}

// The service answers an intruder's registration for this uav_id on the same status instance:
// that rejection must not stop the UAV that the service accepted from us.
TEST_F(LearnerProtocol, SomeoneElsesRejectionDoesNotStopAnAcceptedUav) {
  ASSERT_TRUE(agent.on_status(accepted(scenario)));
  ASSERT_EQ(agent.on_kpi(kpi_for_command()), KpiOutcome::command);
  for (std::uint16_t code : {std::uint16_t{2}, std::uint16_t{3}}) {  // conflicting, wrong writer
    EXPECT_FALSE(
        agent.on_status(rejected(code, "registered through another participant")).has_value());
    EXPECT_EQ(agent.state(), UavState::flying) << "code " << code;
  }
  EXPECT_EQ(agent.on_kpi(kpi_for_command()), KpiOutcome::command);
  agent.on_status(rejected(msg::REASON_INTERNAL_ERROR));
  EXPECT_EQ(agent.state(), UavState::failed);
}

TEST_F(LearnerProtocol, ExpiredStatusMidMissionFails) {
  ASSERT_TRUE(agent.on_status(accepted(scenario)));
  ASSERT_EQ(agent.on_kpi(kpi_for_command()), KpiOutcome::command);
  agent.on_status(rejected(msg::REASON_EXPIRED));
  EXPECT_EQ(agent.failure().kind, FailureKind::expired);
  EXPECT_EQ(agent.segments_done(), 1U);
}

TEST_F(LearnerProtocol, AnEchoThatDiffersFromTheRegistrationFails) {
  msg::RegistrationStatus st = accepted(scenario);
  st.v_max_mps(25.0);
  EXPECT_FALSE(agent.on_status(st).has_value());
  EXPECT_EQ(agent.failure().kind, FailureKind::protocol);
}

TEST_F(LearnerProtocol, FirstCommandIsFeasibleFromVmin) {
  const auto command = agent.on_status(accepted(scenario));
  ASSERT_TRUE(command);
  EXPECT_EQ(command->segment_index, 0U);
  // UCB tries the lowest untried feasible arm first: arm 0, v_min = 1 m/s.
  EXPECT_EQ(command->arm, 0U);
  EXPECT_EQ(command->speed_mps, 1.0);
}

TEST_F(LearnerProtocol, DuplicateKpiIsIgnoredAndAKpiFromTheFutureFails) {
  ASSERT_TRUE(agent.on_status(accepted(scenario)));
  const msg::LinkKpi k0 = kpi_for_command();
  ASSERT_EQ(agent.on_kpi(k0), KpiOutcome::command);
  EXPECT_EQ(agent.on_kpi(k0), KpiOutcome::ignored);  // segment 0 again
  EXPECT_EQ(agent.segments_done(), 1U);
  msg::LinkKpi k5 = kpi_for_command();
  k5.segment_index(5);
  EXPECT_EQ(agent.on_kpi(k5), KpiOutcome::failed);
  EXPECT_EQ(agent.failure().kind, FailureKind::protocol);
}

TEST_F(LearnerProtocol, ARangeWithoutSpeedsOfVFails) {
  ASSERT_TRUE(agent.on_status(accepted(scenario)));
  msg::LinkKpi k = kpi_for_command();
  k.next_v_lo_mps(3.2);  // V = {1, 2, ..., 30}: nothing in [3.2, 3.8]
  k.next_v_hi_mps(3.8);
  EXPECT_EQ(agent.on_kpi(k), KpiOutcome::failed);
  EXPECT_NE(agent.failure().reason.find("no speed of V"), std::string::npos);
}

TEST_F(LearnerProtocol, RangeBoundsAreInclusiveWithinOneNanometrePerSecond) {
  ASSERT_TRUE(agent.on_status(accepted(scenario)));
  msg::LinkKpi k = kpi_for_command();
  k.next_v_lo_mps(4.0 + 5e-10);  // 4 m/s is in, within the 1e-9 slack
  k.next_v_hi_mps(4.0);
  ASSERT_EQ(agent.on_kpi(k), KpiOutcome::command);
  EXPECT_EQ(agent.next_command()->speed_mps, 4.0);
  EXPECT_EQ(agent.next_command()->segment_index, 1U);
}

TEST_F(LearnerProtocol, NoServingCellAtTheSegmentEndIsTaken) {
  // The a3 model: a UAV re-establishing after a radio link failure may have no cell.
  ASSERT_TRUE(agent.on_status(accepted(scenario)));
  msg::LinkKpi k = kpi_for_command();
  k.serving_cell(msg::NO_CELL);
  k.rlf_count_segment(1);
  k.interruption_s(0.5);
  ASSERT_EQ(agent.on_kpi(k), KpiOutcome::command) << agent.failure().reason;
  EXPECT_TRUE(agent.run().segments.back().serving_cells.empty());
  EXPECT_EQ(agent.run().segments.back().rlf_count, 1U);
  EXPECT_EQ(agent.run().summary.rlfs, 1U);
}

TEST_F(LearnerProtocol, DoneFlagMustComeWithTheLastSegment) {
  ASSERT_TRUE(agent.on_status(accepted(scenario)));
  msg::LinkKpi k = kpi_for_command();
  k.done(true);  // segment 0 of 6
  EXPECT_EQ(agent.on_kpi(k), KpiOutcome::failed);
  EXPECT_EQ(agent.failure().kind, FailureKind::protocol);
}

TEST_F(LearnerProtocol, NonFiniteKpiFailsInsteadOfPoisoningThePolicy) {
  ASSERT_TRUE(agent.on_status(accepted(scenario)));
  msg::LinkKpi k = kpi_for_command();
  k.rho_d(std::nan(""));
  EXPECT_EQ(agent.on_kpi(k), KpiOutcome::failed);
  EXPECT_EQ(agent.failure().kind, FailureKind::internal);
}

TEST_F(LearnerProtocol, RestartFliesFromSegmentZeroWithAFreshPolicy) {
  ASSERT_TRUE(agent.on_status(accepted(scenario)));
  ASSERT_EQ(agent.on_kpi(kpi_for_command()), KpiOutcome::command);
  ASSERT_EQ(agent.on_kpi(kpi_for_command()), KpiOutcome::command);
  const auto command = agent.restart(accepted(scenario));
  ASSERT_TRUE(command);
  EXPECT_EQ(command->segment_index, 0U);
  EXPECT_EQ(command->arm, 0U);  // a fresh UCB starts with arm 0 again
  EXPECT_EQ(agent.segments_done(), 0U);
  EXPECT_EQ(agent.state(), UavState::registered);
}

TEST_F(LearnerProtocol, StatusesAfterTheEndAreIgnored) {
  agent.fail(FailureKind::timed_out, "test");
  EXPECT_FALSE(agent.on_status(accepted(scenario)).has_value());
  EXPECT_FALSE(agent.fail(FailureKind::internal, "again"));
  EXPECT_EQ(agent.failure().kind, FailureKind::timed_out);
}

}  // namespace
}  // namespace skylink::agent
