#include "mission_test_support.hpp"

#include <gtest/gtest.h>

#include "skylink/mission/policy_spec.hpp"
#include "skylink/mission/reward.hpp"

namespace skylink::test {

Scenario small_mission_scenario() {
  Scenario s;
  s.network.area_m = {2000.0, 2000.0};
  s.network.isd_m = 1000.0;
  s.mission.path_length_m = 1000.0;
  s.mission.segments = 20;
  s.mission.leg_length_m = 300.0;
  s.mission.sample_spacing_m = 1.0;
  s.radio_map.cache_dir = "none";  // radio maps in memory only: tests write no cache files
  return s;
}

const MissionWorld& small_world() {
  static const MissionWorld world(small_mission_scenario());
  return world;
}

MissionRun fly(const MissionWorld& world, const std::string& policy, std::uint64_t seed,
               bool record_samples) {
  Mission mission = world.make_mission(seed);
  auto p = make_policy(parse_policy_spec(policy), mission.plan().speeds_mps,
                       world.scenario().learning, seed);
  const RewardFunction reward(world.scenario().learning, mission.plan().speeds_mps, world.power());
  auto sampler = world.make_exact_sampler();
  return run_mission(mission, *p, reward, *sampler, record_samples);
}

std::size_t RecordingPolicy::select(std::span<const std::size_t> feasible_arms) {
  offered_.emplace_back(feasible_arms.begin(), feasible_arms.end());
  chosen_.push_back(inner_->select(feasible_arms));
  return chosen_.back();
}

void expect_identical(const SegmentResult& a, const SegmentResult& b) {
  SCOPED_TRACE("segment " + std::to_string(a.index));
  EXPECT_EQ(a.index, b.index);
  EXPECT_EQ(a.arm, b.arm);
  EXPECT_EQ(a.entry_speed_mps, b.entry_speed_mps);
  EXPECT_EQ(a.speed_mps, b.speed_mps);
  EXPECT_EQ(a.start_time_s, b.start_time_s);
  EXPECT_EQ(a.duration_s, b.duration_s);
  EXPECT_EQ(a.distance_m, b.distance_m);
  EXPECT_EQ(a.energy_J, b.energy_J);
  EXPECT_EQ(a.mean_power_W, b.mean_power_W);
  EXPECT_EQ(a.disconnected_s, b.disconnected_s);
  EXPECT_EQ(a.rho_d, b.rho_d);
  EXPECT_EQ(a.ho_count, b.ho_count);
  EXPECT_EQ(a.ho_total, b.ho_total);
  EXPECT_EQ(a.mean_sinr_dB, b.mean_sinr_dB);
  EXPECT_EQ(a.mean_rate_bps, b.mean_rate_bps);
  EXPECT_EQ(a.serving_cells, b.serving_cells);
  EXPECT_EQ(a.end_position.x_m, b.end_position.x_m);
  EXPECT_EQ(a.end_position.y_m, b.end_position.y_m);
  EXPECT_EQ(a.done, b.done);
}

void expect_identical(const SampleRecord& a, const SampleRecord& b) {
  EXPECT_EQ(a.t_s, b.t_s);
  EXPECT_EQ(a.x_m, b.x_m);
  EXPECT_EQ(a.y_m, b.y_m);
  EXPECT_EQ(a.speed_mps, b.speed_mps);
  EXPECT_EQ(a.serving_cell, b.serving_cell);
  EXPECT_EQ(a.sinr_dB, b.sinr_dB);
  EXPECT_EQ(a.rate_bps, b.rate_bps);
  EXPECT_EQ(a.disconnected, b.disconnected);
}

void expect_identical(const MissionSummary& a, const MissionSummary& b) {
  EXPECT_EQ(a.segments, b.segments);
  EXPECT_EQ(a.distance_m, b.distance_m);
  EXPECT_EQ(a.travel_time_s, b.travel_time_s);
  EXPECT_EQ(a.energy_J, b.energy_J);
  EXPECT_EQ(a.mean_power_W, b.mean_power_W);
  EXPECT_EQ(a.disconnected_s, b.disconnected_s);
  EXPECT_EQ(a.handovers, b.handovers);
  EXPECT_EQ(a.ho_rate_per_s, b.ho_rate_per_s);
  EXPECT_EQ(a.ho_rate_per_km, b.ho_rate_per_km);
  EXPECT_EQ(a.mean_speed_mps, b.mean_speed_mps);
}

void expect_identical(const MissionRun& a, const MissionRun& b) {
  EXPECT_EQ(a.policy, b.policy);
  EXPECT_EQ(a.seed, b.seed);
  ASSERT_EQ(a.segments.size(), b.segments.size());
  for (std::size_t k = 0; k < a.segments.size(); ++k)
    expect_identical(a.segments[k], b.segments[k]);
  EXPECT_EQ(a.rewards, b.rewards);
  EXPECT_EQ(a.mean_handovers, b.mean_handovers);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    SCOPED_TRACE("sample " + std::to_string(k));
    expect_identical(a.samples[k], b.samples[k]);
  }
  expect_identical(a.summary, b.summary);
}

void expect_identical(const Stat& a, const Stat& b, const std::string& what) {
  EXPECT_EQ(a.mean, b.mean) << what;
  EXPECT_EQ(a.ci95, b.ci95) << what;
}

void expect_identical(const SweepRow& a, const SweepRow& b) {
  SCOPED_TRACE("value " + std::to_string(a.value) + " policy " + a.policy);
  EXPECT_EQ(a.value, b.value);
  EXPECT_EQ(a.policy, b.policy);
  expect_identical(a.speed_mps, b.speed_mps, "speed_mps");
  expect_identical(a.travel_time_s, b.travel_time_s, "travel_time_s");
  expect_identical(a.mean_power_W, b.mean_power_W, "mean_power_W");
  expect_identical(a.disconnected_s, b.disconnected_s, "disconnected_s");
  expect_identical(a.ho_rate_per_s, b.ho_rate_per_s, "ho_rate_per_s");
  expect_identical(a.ho_rate_per_km, b.ho_rate_per_km, "ho_rate_per_km");
  expect_identical(a.energy_J, b.energy_J, "energy_J");
  EXPECT_EQ(a.f, b.f);
  EXPECT_EQ(a.f_lo, b.f_lo);
  EXPECT_EQ(a.f_hi, b.f_hi);
}

}  // namespace skylink::test
