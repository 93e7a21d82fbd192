// The per-segment measurements of Algorithm 1 (rho_D, n_HO, P_u, serving cells) add up to the
// mission's summary and agree with the recorded link samples.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "mission_test_support.hpp"
#include "skylink/mission/replay_sampler.hpp"

namespace skylink {
namespace {

std::uint32_t serving_changes(const std::vector<SampleRecord>& samples) {
  std::uint32_t changes = 0;
  for (std::size_t k = 1; k < samples.size(); ++k) {
    changes += samples[k].serving_cell != samples[k - 1].serving_cell ? 1 : 0;
  }
  return changes;
}

// The segment holding the sample at arc length s: segments own [start, end), as the mission
// walks them (a sample on a border belongs to the later segment).
std::size_t segment_of(const MissionPlan& plan, double s_m) {
  std::size_t k = 0;
  while (k + 1 < plan.segments && plan.segment_start_m(k + 1) <= s_m + 1e-9) ++k;
  return k;
}

struct Flight {
  std::string policy;
  std::uint64_t seed;
};

class SegmentBookkeeping : public ::testing::TestWithParam<Flight> {};

TEST_P(SegmentBookkeeping, SegmentsAddUpAndAgreeWithTheSamples) {
  const MissionWorld& world = test::small_world();
  const MissionRun run = test::fly(world, GetParam().policy, GetParam().seed, true);
  const MissionPlan plan = world.make_mission(GetParam().seed).plan();
  const MissionSummary& summary = run.summary;
  ASSERT_EQ(run.segments.size(), 20u);
  EXPECT_EQ(summary.segments, 20u);

  double time_s = 0.0, distance_m = 0.0, energy_J = 0.0, disconnected_s = 0.0;
  std::uint32_t handovers = 0;
  for (std::size_t k = 0; k < run.segments.size(); ++k) {
    const SegmentResult& s = run.segments[k];
    SCOPED_TRACE("segment " + std::to_string(k));
    EXPECT_EQ(s.index, k);
    EXPECT_EQ(s.start_time_s, time_s);
    EXPECT_NEAR(s.distance_m, 50.0, 1e-9);
    EXPECT_GE(s.rho_d, 0.0);
    EXPECT_LE(s.rho_d, 1.0);
    EXPECT_EQ(s.rho_d, s.disconnected_s / s.duration_s);
    EXPECT_EQ(s.mean_power_W, s.energy_J / s.duration_s);
    handovers += s.ho_count;
    EXPECT_EQ(s.ho_total, handovers);
    EXPECT_EQ(s.done, k + 1 == run.segments.size());
    const Point2 end = plan.trajectory->position_at(plan.segment_start_m(k + 1));
    EXPECT_EQ(s.end_position.x_m, end.x_m);
    EXPECT_EQ(s.end_position.y_m, end.y_m);
    // serving_cells lists the cells in serving order, a new entry at each change. Its first
    // entry is the cell of the segment's first sample; n_HO also counts a change between the
    // previous segment's last sample and this first one, which adds no entry. So the list has
    // n_HO + 1 entries when the segment starts on the previous segment's last cell (always for
    // the first segment), and n_HO entries when a handover happens right at the border.
    ASSERT_FALSE(s.serving_cells.empty());
    for (std::size_t c = 1; c < s.serving_cells.size(); ++c) {
      EXPECT_NE(s.serving_cells[c], s.serving_cells[c - 1]);
    }
    const bool continues =
        k == 0 || s.serving_cells.front() == run.segments[k - 1].serving_cells.back();
    EXPECT_EQ(s.serving_cells.size(), s.ho_count + (continues ? 1u : 0u))
        << "ho_count " << s.ho_count << ", continues " << continues;
    time_s += s.duration_s;
    distance_m += s.distance_m;
    energy_J += s.energy_J;
    disconnected_s += s.disconnected_s;
  }
  EXPECT_EQ(summary.travel_time_s, time_s);
  EXPECT_NEAR(distance_m, 1000.0, 1e-9);
  EXPECT_NEAR(summary.distance_m, plan.trajectory->length_m(), 1e-9);
  EXPECT_EQ(summary.energy_J, energy_J);
  EXPECT_EQ(summary.disconnected_s, disconnected_s);
  EXPECT_EQ(summary.handovers, handovers);
  EXPECT_EQ(summary.mean_power_W, summary.energy_J / summary.travel_time_s);
  EXPECT_EQ(summary.ho_rate_per_s, summary.handovers / summary.travel_time_s);
  EXPECT_DOUBLE_EQ(summary.ho_rate_per_km, summary.handovers / 1.0);  // 1 km path
  EXPECT_EQ(summary.mean_speed_mps, summary.distance_m / summary.travel_time_s);

  // One sample per metre, in order, at k * spacing along the path.
  ASSERT_EQ(run.samples.size(), 1000u);
  EXPECT_EQ(summary.handovers, serving_changes(run.samples));
  std::vector<std::vector<std::int32_t>> cells_of_segment(run.segments.size());
  double disconnected_from_samples_s = 0.0;
  for (std::size_t k = 0; k < run.samples.size(); ++k) {
    const SampleRecord& r = run.samples[k];
    const double s_m = static_cast<double>(k) * plan.sample_spacing_m;
    const Point2 xy = plan.trajectory->position_at(s_m);
    EXPECT_EQ(r.x_m, xy.x_m);
    EXPECT_EQ(r.y_m, xy.y_m);
    auto& cells = cells_of_segment[segment_of(plan, s_m)];
    if (cells.empty() || cells.back() != r.serving_cell) cells.push_back(r.serving_cell);
    // A sample's state holds until the next sample (the last one until the end).
    const double until_s = k + 1 < run.samples.size() ? run.samples[k + 1].t_s : time_s;
    if (r.disconnected) disconnected_from_samples_s += until_s - r.t_s;
  }
  for (std::size_t k = 0; k < run.segments.size(); ++k) {
    EXPECT_EQ(run.segments[k].serving_cells, cells_of_segment[k]) << "segment " << k;
  }
  EXPECT_NEAR(summary.disconnected_s, disconnected_from_samples_s, 1e-9 * time_s);

  // With 0 dB hysteresis the serving cell is the strongest at each sample, whatever the speed:
  // the handovers are those of the path's recorded link states.
  ASSERT_EQ(world.scenario().link.handover_hysteresis_dB, 0.0);
  auto exact = world.make_exact_sampler();
  const std::vector<LinkState> states = record_path_states(plan, *exact);
  ASSERT_EQ(states.size(), run.samples.size());
  std::uint32_t path_changes = 0;
  for (std::size_t k = 1; k < states.size(); ++k) {
    path_changes += states[k].serving != states[k - 1].serving ? 1 : 0;
  }
  EXPECT_EQ(summary.handovers, path_changes);
}

INSTANTIATE_TEST_SUITE_P(Flights, SegmentBookkeeping,
                         ::testing::Values(Flight{"random", 1}, Flight{"random", 2},
                                           Flight{"ucb", 3}, Flight{"thompson", 4},
                                           Flight{"fixed:12", 5}),
                         [](const auto& test_info) {
                           std::string name = test_info.param.policy + "_seed" +
                                              std::to_string(test_info.param.seed);
                           for (char& c : name) {
                             if (c == ':') c = '_';
                           }
                           return name;
                         });

}  // namespace
}  // namespace skylink
