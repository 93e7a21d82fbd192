#include "mission_reference.hpp"

#include <gtest/gtest.h>

#include "skylink/dds/kpi_translation.hpp"
#include "skylink/mission/mission_runner.hpp"
#include "skylink/mission/mission_world.hpp"
#include "skylink/mobility/speed_profile.hpp"

namespace skylink::netsvc::testing {

ReferenceRun reference_run(const Scenario& base, std::uint32_t uav_id, std::uint64_t seed,
                           const PolicySpec& spec) {
  Scenario scenario = base;
  scenario.mission.seed = seed;
  const MissionWorld world(scenario);
  Mission mission = world.make_mission(seed);
  const MissionPlan& plan = mission.plan();
  auto policy = make_policy(spec, plan.speeds_mps, scenario.learning, seed);
  const RewardFunction reward(scenario.learning, plan.speeds_mps, world.power());
  auto sampler = world.make_sampler(plan.altitude_m);
  const MissionRun run = run_mission(mission, *policy, reward, *sampler);

  ReferenceRun out;
  for (const SegmentResult& segment : run.segments) {
    // The next segment's feasible arms, as Mission::feasible_arms() gives them after it.
    std::vector<std::size_t> next;
    if (!segment.done) {
      next = feasible_arms(plan.speeds_mps, segment.speed_mps, plan.a_max_mps2,
                           plan.segment_length_m());
    }
    out.kpis.push_back(dds::to_dds_kpi(uav_id, segment, plan.altitude_m,
                                       dds::next_speed_range(plan.speeds_mps, next)));
    out.speeds_mps.push_back(segment.speed_mps);
  }
  return out;
}

void expect_same_kpi(const msg::LinkKpi& a, const msg::LinkKpi& e) {
  const std::uint32_t k = e.segment_index();
  EXPECT_EQ(a.uav_id(), e.uav_id()) << "segment " << k;
  EXPECT_EQ(a.segment_index(), e.segment_index()) << "segment " << k;
  EXPECT_EQ(a.x_m(), e.x_m()) << "segment " << k;
  EXPECT_EQ(a.y_m(), e.y_m()) << "segment " << k;
  EXPECT_EQ(a.z_m(), e.z_m()) << "segment " << k;
  EXPECT_EQ(a.serving_cell(), e.serving_cell()) << "segment " << k;
  EXPECT_EQ(a.mean_sinr_dB(), e.mean_sinr_dB()) << "segment " << k;
  EXPECT_EQ(a.mean_rate_bps(), e.mean_rate_bps()) << "segment " << k;
  EXPECT_EQ(a.rho_d(), e.rho_d()) << "segment " << k;
  EXPECT_EQ(a.ho_count_segment(), e.ho_count_segment()) << "segment " << k;
  EXPECT_EQ(a.ho_count_total(), e.ho_count_total()) << "segment " << k;
  EXPECT_EQ(a.ho_failures_segment(), e.ho_failures_segment()) << "segment " << k;
  EXPECT_EQ(a.rlf_count_segment(), e.rlf_count_segment()) << "segment " << k;
  EXPECT_EQ(a.ping_pongs_segment(), e.ping_pongs_segment()) << "segment " << k;
  EXPECT_EQ(a.interruption_s(), e.interruption_s()) << "segment " << k;
  EXPECT_EQ(a.mean_power_W(), e.mean_power_W()) << "segment " << k;
  EXPECT_EQ(a.energy_J(), e.energy_J()) << "segment " << k;
  EXPECT_EQ(a.duration_s(), e.duration_s()) << "segment " << k;
  EXPECT_EQ(a.distance_m(), e.distance_m()) << "segment " << k;
  EXPECT_EQ(a.next_v_lo_mps(), e.next_v_lo_mps()) << "segment " << k;
  EXPECT_EQ(a.next_v_hi_mps(), e.next_v_hi_mps()) << "segment " << k;
  EXPECT_EQ(a.done(), e.done()) << "segment " << k;
}

}  // namespace skylink::netsvc::testing
