// A3-style handover hysteresis: the UAV keeps its serving cell until another cell's mean
// received power exceeds it by more than the hysteresis (3GPP TS 36.331, event A3 with offset).
#include <gtest/gtest.h>

#include <cmath>

#include "mission_test_support.hpp"
#include "skylink/common/units.hpp"
#include "skylink/mission/exact_sampler.hpp"

namespace skylink {
namespace {

CellPowers powers_mW(std::initializer_list<double> mean_mW) {
  CellPowers p;
  p.mean_mW.resize(static_cast<Eigen::Index>(mean_mW.size()));
  Eigen::Index k = 0;
  for (double v : mean_mW) p.mean_mW[k++] = v;
  p.mean_los_mW = p.mean_mW;
  p.mean_nlos_mW = p.mean_mW;
  p.los_probability = Eigen::ArrayXd::Ones(p.mean_mW.size());
  return p;
}

TEST(SelectServing, KeepsThePreviousCellWithinTheHysteresis) {
  const double h3 = db_to_linear(3.0);  // 1.995...
  // Cell 2 is strongest at 2.5 mW.
  const CellPowers p = powers_mW({1.0, 1.5, 2.5});
  EXPECT_EQ(select_serving(p, 2, -1, h3), 2u);  // first sample: the strongest
  EXPECT_EQ(select_serving(p, 2, 2, h3), 2u);   // already on the strongest
  EXPECT_EQ(select_serving(p, 2, 1, h3), 1u);   // 2.5 / 1.5 = 2.2 dB < 3 dB: keep cell 1
  EXPECT_EQ(select_serving(p, 2, 0, h3), 2u);   // 2.5 / 1.0 = 4.0 dB > 3 dB: switch
  // 0 dB: always the strongest, unless the previous cell is exactly as strong.
  EXPECT_EQ(select_serving(p, 2, 1, 1.0), 2u);
  EXPECT_EQ(select_serving(powers_mW({2.0, 2.0}), 0, 1, 1.0), 1u);
  // Exactly at the hysteresis (a factor 2 here) the UAV stays: it must exceed it.
  const CellPowers edge = powers_mW({1.0, 2.0});
  EXPECT_EQ(select_serving(edge, 1, 0, 2.0), 0u);
  EXPECT_EQ(select_serving(edge, 1, 0, std::nextafter(2.0, 0.0)), 1u);
}

TEST(Hysteresis, NeverAddsHandoversToAMission) {
  // With hysteresis every handover goes to the currently strongest cell and needs the
  // strongest cell to have changed since the last one, so it cannot hand over more often.
  Scenario with = test::small_mission_scenario();
  with.link.handover_hysteresis_dB = 3.0;
  const MissionWorld world_3dB(with);
  const MissionWorld& world_0dB = test::small_world();
  std::uint32_t total_0dB = 0, total_3dB = 0;
  for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u, 6u}) {
    const MissionRun a = test::fly(world_0dB, "random", seed);
    const MissionRun b = test::fly(world_3dB, "random", seed);
    EXPECT_LE(b.summary.handovers, a.summary.handovers) << "seed " << seed;
    // The path does not depend on the hysteresis.
    EXPECT_EQ(a.segments.back().end_position.x_m, b.segments.back().end_position.x_m);
    total_0dB += a.summary.handovers;
    total_3dB += b.summary.handovers;
  }
  EXPECT_GT(total_0dB, 0u) << "the test paths should cross cell borders";
  EXPECT_LE(total_3dB, total_0dB);
}

}  // namespace
}  // namespace skylink
