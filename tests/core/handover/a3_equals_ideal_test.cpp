// The a3 model reduces to the ideal one: without fading, filter, time-to-trigger, offset,
// delays or radio link failures, and with one measurement instant per path sample, event A3
// with hysteresis H is the ideal model's rule "the strongest cell once it beats the serving
// one by more than H" (exact_sampler.hpp select_serving). Every segment must then hand over
// as often and to the same cells. With its default parameters the a3 model must differ,
// reproduce itself bit for bit, and keep its segment bookkeeping.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include "skylink/config/validate_scenario.hpp"
#include "skylink/mission/exact_sampler.hpp"
#include "skylink/mission/mission_runner.hpp"
#include "skylink/mission/mission_world.hpp"
#include "skylink/mission/policy_spec.hpp"
#include "skylink/mission/reward.hpp"
#include "skylink/radiomap/radio_map.hpp"

namespace skylink {
namespace {

const std::vector<std::uint64_t> kSeeds{1, 2, 3};

// A 2 km x 2 km area of the default network, a 2 km path of 40 segments, one speed of
// 10 m/s: 0.1 s per 1 m path sample, and no acceleration ramp; a coarser radio map.
Scenario small_scenario() {
  Scenario s;
  s.network.area_m = {2000.0, 2000.0};
  s.mission.path_length_m = 2000.0;
  s.mission.segments = 40;
  s.mission.leg_length_m = 500.0;
  s.mission.sample_spacing_m = 1.0;
  s.uav.v_min_mps = s.uav.v_max_mps = 10.0;
  s.radio_map.step_m = 10.0;       // a quarter of the default's points: built in about a second
  s.radio_map.cache_dir = "none";  // radio maps in memory only: tests write no cache files
  return s;
}

// The a3 model stripped to event A3 with hysteresis H, evaluated once per path sample.
Scenario reduced_a3_scenario(double hysteresis_dB) {
  Scenario s = small_scenario();
  HandoverConfig& h = s.link.handover;
  h.model = "a3";
  h.l1_period_s = h.l3_period_s = 0.1;
  h.time_to_trigger_s = 0.0;
  h.filter_coefficient = 0;
  h.fading = false;
  h.rlf.enabled = false;
  h.preparation_s = 0.0;
  h.execution_s = 0.0;
  h.a3_offset_dB = 0.0;
  h.hysteresis_dB = hysteresis_dB;
  return s;
}

Scenario default_a3_scenario() {
  Scenario s = small_scenario();
  s.link.handover.model = "a3";
  return s;
}

std::string errors_of(const Scenario& s) {
  return format_errors(validate_scenario(s));
}

// The ideal model's world; its radio map (the network is the same in every world here)
// serves every mission, so the map is built once.
const MissionWorld& ideal_world() {
  static const MissionWorld world(small_scenario());
  return world;
}

std::unique_ptr<LinkSampler> make_sampler(bool radio_map, double hysteresis_dB) {
  const MissionWorld& w = ideal_world();
  if (!radio_map) return std::make_unique<ExactSampler>(w.link_model(), hysteresis_dB);
  return std::make_unique<RadioMapSampler>(w.radio_map(w.scenario().uav.altitude_m), w.link_model(),
                                           hysteresis_dB);
}

MissionRun fly(const MissionWorld& world, std::uint64_t seed, LinkSampler& sampler,
               bool record_samples = false) {
  Mission mission = world.make_mission(seed);
  auto policy = make_policy(parse_policy_spec("fixed:10"), mission.plan().speeds_mps,
                            world.scenario().learning, seed);
  const RewardFunction reward(world.scenario().learning, mission.plan().speeds_mps, world.power());
  return run_mission(mission, *policy, reward, sampler, record_samples);
}

// The ideal model's run with hysteresis H.
MissionRun fly_ideal(std::uint64_t seed, bool radio_map, double hysteresis_dB) {
  auto sampler = make_sampler(radio_map, hysteresis_dB);
  return fly(ideal_world(), seed, *sampler);
}

// The cells in the order they served over the whole mission, repeats collapsed.
std::vector<std::int32_t> serving_sequence(const MissionRun& run) {
  std::vector<std::int32_t> cells;
  for (const SegmentResult& s : run.segments) {
    for (const std::int32_t c : s.serving_cells) {
      if (cells.empty() || cells.back() != c) cells.push_back(c);
    }
  }
  return cells;
}

TEST(A3Model, ScenariosOfTheseTestsAreValid) {
  EXPECT_EQ(errors_of(small_scenario()), "");
  EXPECT_EQ(errors_of(reduced_a3_scenario(0.0)), "");
  EXPECT_EQ(errors_of(reduced_a3_scenario(3.0)), "");
  EXPECT_EQ(errors_of(default_a3_scenario()), "");
}

TEST(A3Model, ReducedToEventA3WithHysteresisItIsTheIdealModel) {
  std::uint32_t handovers = 0;
  for (const double hysteresis_dB : {0.0, 3.0}) {
    const MissionWorld a3_world(reduced_a3_scenario(hysteresis_dB));
    for (const bool radio_map : {false, true}) {
      for (const std::uint64_t seed : kSeeds) {
        SCOPED_TRACE("H = " + std::to_string(hysteresis_dB) + " dB, " +
                     (radio_map ? "radio map" : "exact model") + ", seed " + std::to_string(seed));
        const MissionRun ideal = fly_ideal(seed, radio_map, hysteresis_dB);
        // The a3 link asks the sampler for the strongest cell only: its hysteresis is A3's.
        auto sampler = make_sampler(radio_map, 0.0);
        const MissionRun a3 = fly(a3_world, seed, *sampler);
        ASSERT_EQ(a3.segments.size(), ideal.segments.size());
        for (std::size_t k = 0; k < a3.segments.size(); ++k) {
          SCOPED_TRACE("segment " + std::to_string(k));
          EXPECT_EQ(a3.segments[k].ho_count, ideal.segments[k].ho_count);
          EXPECT_EQ(a3.segments[k].serving_cells, ideal.segments[k].serving_cells);
          EXPECT_EQ(a3.segments[k].ho_failures, 0u);
          EXPECT_EQ(a3.segments[k].rlf_count, 0u);
          EXPECT_EQ(a3.segments[k].interruption_s, 0.0);
        }
        EXPECT_EQ(a3.summary.handovers, ideal.summary.handovers);
        handovers += ideal.summary.handovers;
      }
    }
  }
  EXPECT_GT(handovers, 0u) << "the test paths should cross cell borders";
}

TEST(A3Model, WithItsDefaultsItDiffersFromTheIdealModel) {
  // Fading, L3 filter, TTT 160 ms and a 2 dB offset: the a3 model does something.
  const MissionWorld a3_world(default_a3_scenario());
  std::size_t compared = 0;
  for (const std::uint64_t seed : kSeeds) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const MissionRun ideal = fly_ideal(seed, false, 0.0);
    if (ideal.summary.handovers == 0) continue;
    ++compared;
    auto sampler = make_sampler(false, 0.0);
    const MissionRun a3 = fly(a3_world, seed, *sampler);
    EXPECT_TRUE(a3.summary.handovers < ideal.summary.handovers ||
                serving_sequence(a3) != serving_sequence(ideal))
        << "a3 " << a3.summary.handovers << " handovers, ideal " << ideal.summary.handovers;
  }
  EXPECT_GT(compared, 0u) << "the test paths should cross cell borders";
}

void expect_same(const SegmentResult& a, const SegmentResult& b) {
  SCOPED_TRACE("segment " + std::to_string(a.index));
  EXPECT_EQ(a.index, b.index);
  EXPECT_EQ(a.start_time_s, b.start_time_s);
  EXPECT_EQ(a.duration_s, b.duration_s);
  EXPECT_EQ(a.disconnected_s, b.disconnected_s);
  EXPECT_EQ(a.ho_count, b.ho_count);
  EXPECT_EQ(a.ho_total, b.ho_total);
  EXPECT_EQ(a.ho_failures, b.ho_failures);
  EXPECT_EQ(a.rlf_count, b.rlf_count);
  EXPECT_EQ(a.ping_pongs, b.ping_pongs);
  EXPECT_EQ(a.interruption_s, b.interruption_s);
  EXPECT_EQ(a.mean_sinr_dB, b.mean_sinr_dB);
  EXPECT_EQ(a.mean_rate_bps, b.mean_rate_bps);
  EXPECT_EQ(a.serving_cells, b.serving_cells);
}

TEST(A3Model, SameSeedReproducesTheMissionBitForBit) {
  const MissionWorld a3_world(default_a3_scenario());
  for (const bool radio_map : {false, true}) {
    SCOPED_TRACE(radio_map ? "radio map" : "exact model");
    auto sampler_a = make_sampler(radio_map, 0.0);
    auto sampler_b = make_sampler(radio_map, 0.0);
    const MissionRun a = fly(a3_world, 2, *sampler_a, true);
    const MissionRun b = fly(a3_world, 2, *sampler_b, true);
    ASSERT_EQ(a.segments.size(), b.segments.size());
    for (std::size_t k = 0; k < a.segments.size(); ++k) expect_same(a.segments[k], b.segments[k]);
    ASSERT_EQ(a.samples.size(), b.samples.size());
    for (std::size_t k = 0; k < a.samples.size(); ++k) {
      SCOPED_TRACE("instant " + std::to_string(k));
      EXPECT_EQ(a.samples[k].t_s, b.samples[k].t_s);
      EXPECT_EQ(a.samples[k].serving_cell, b.samples[k].serving_cell);
      EXPECT_EQ(a.samples[k].sinr_dB, b.samples[k].sinr_dB);
      EXPECT_EQ(a.samples[k].rate_bps, b.samples[k].rate_bps);
      EXPECT_EQ(a.samples[k].disconnected, b.samples[k].disconnected);
    }
    EXPECT_EQ(a.rewards, b.rewards);
    // Another seed flies another path and draws other fading.
    auto sampler_c = make_sampler(radio_map, 0.0);
    const MissionRun c = fly(a3_world, 3, *sampler_c, true);
    EXPECT_NE(serving_sequence(a), serving_sequence(c));
  }
}

// Sums over the segments against the summary, and interruption within disconnection.
void expect_bookkeeping(const MissionRun& run, const MissionSummary& mission_summary) {
  std::uint32_t handovers = 0, failures = 0, rlfs = 0, ping_pongs = 0;
  double interruption_s = 0.0;
  for (const SegmentResult& s : run.segments) {
    SCOPED_TRACE("segment " + std::to_string(s.index));
    handovers += s.ho_count;
    failures += s.ho_failures;
    rlfs += s.rlf_count;
    ping_pongs += s.ping_pongs;
    interruption_s += s.interruption_s;
    EXPECT_EQ(s.ho_total, handovers);
    EXPECT_GE(s.interruption_s, 0.0);
    EXPECT_LE(s.interruption_s, s.disconnected_s);
    EXPECT_LE(s.disconnected_s, s.duration_s * (1.0 + 1e-12));
  }
  for (const MissionSummary* summary : {&run.summary, &mission_summary}) {
    EXPECT_EQ(summary->handovers, handovers);
    EXPECT_EQ(summary->ho_failures, failures);
    EXPECT_EQ(summary->rlfs, rlfs);
    EXPECT_EQ(summary->ping_pongs, ping_pongs);
    EXPECT_DOUBLE_EQ(summary->interruption_s, interruption_s);
  }
}

TEST(A3Model, SegmentsAddUpToTheSummary) {
  // The defaults, and a harsher radio link (Qout 0 dB, Qin 2 dB, a 1 s TTT) that fails
  // often: RLFs, handover failures and re-establishments all happen.
  Scenario harsh = default_a3_scenario();
  harsh.link.handover.rlf.q_out_dB = 0.0;
  harsh.link.handover.rlf.q_in_dB = 2.0;
  harsh.link.handover.time_to_trigger_s = 1.024;
  ASSERT_EQ(errors_of(harsh), "");
  HandoverEventTotals totals;
  std::uint32_t handovers = 0;
  for (const Scenario& scenario : {default_a3_scenario(), harsh}) {
    const MissionWorld world(scenario);
    for (const std::uint64_t seed : kSeeds) {
      SCOPED_TRACE("seed " + std::to_string(seed) + ", q_out " +
                   std::to_string(scenario.link.handover.rlf.q_out_dB));
      Mission mission = world.make_mission(seed);
      auto policy = make_policy(parse_policy_spec("ucb"), mission.plan().speeds_mps,
                                world.scenario().learning, seed);
      const RewardFunction reward(world.scenario().learning, mission.plan().speeds_mps,
                                  world.power());
      auto sampler = make_sampler(true, 0.0);
      const MissionRun run = run_mission(mission, *policy, reward, *sampler);
      expect_bookkeeping(run, mission.summary());
      for (const SegmentResult& s : run.segments) totals.add(s);
      handovers += run.summary.handovers;
    }
  }
  // The sums above must not be sums of zeros.
  EXPECT_GT(handovers, 0u);
  EXPECT_GT(totals.ho_failures, 0u);
  EXPECT_GT(totals.rlfs, 0u);
  EXPECT_GT(totals.interruption_s, 0.0);
}

}  // namespace
}  // namespace skylink
