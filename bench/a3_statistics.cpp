// Do the a3 model's shortcuts change its handover statistics? The same missions (fixed
// speeds, 10 km, h = 150 m) four ways:
//   reference: every cell a measurement candidate at every sample, exact powers, the exact
//              link model;
//   table:     the neighbour table's candidates, exact powers, the exact link model;
//   tables:    the neighbour table's candidates with their interpolated powers
//              (tile_powers.hpp), the tile corners' states of a serving cell that is not the
//              strongest (corner_states.hpp), the exact link model otherwise;
//   default:   as tables, with the radio map for the strongest cell's link.
// Fading draws follow the measured cells, so runs differ sample by sample: the comparison is
// of means over missions, with 95 % confidence half-widths.
// Usage: a3_statistics [MISSIONS per speed, default 10]. Exit 2 on a bad argument.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "skylink/mission/mission_runner.hpp"
#include "skylink/mission/mission_world.hpp"
#include "skylink/mission/policy_spec.hpp"
#include "skylink/mobility/random.hpp"

namespace {

using namespace skylink;

struct Tally {
  std::vector<double> ho, hof, rlf, pp, td_s;
  void add(const MissionSummary& s) {
    ho.push_back(s.handovers);
    hof.push_back(s.ho_failures);
    rlf.push_back(s.rlfs);
    pp.push_back(s.ping_pongs);
    td_s.push_back(s.disconnected_s);
  }
};

std::string mean_ci(const std::vector<double>& x) {
  const auto n = static_cast<double>(x.size());
  double mean = 0.0, var = 0.0;
  for (double v : x) mean += v / n;
  for (double v : x) var += (v - mean) * (v - mean) / (n - 1.0);
  char text[64];
  std::snprintf(text, sizeof text, "%.2f ± %.2f", mean, 1.96 * std::sqrt(var / n));
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  const int missions = argc > 1 ? std::atoi(argv[1]) : 10;
  if (missions < 2) {
    std::fprintf(stderr, "a3_statistics: MISSIONS: got '%s', allowed a whole number >= 2\n",
                 argc > 1 ? argv[1] : "");
    return 2;
  }
  Scenario scenario;
  scenario.link.handover.model = "a3";
  const MissionWorld world(scenario);
  const double altitude_m = scenario.uav.altitude_m;
  const auto tables_context = world.measurement_context(altitude_m);
  auto exact_context = std::make_shared<MeasurementContext>(*tables_context);
  exact_context->tile_powers = nullptr;
  exact_context->corner_states = nullptr;
  auto all_cells = std::make_shared<MeasurementContext>(*exact_context);
  all_cells->neighbours = nullptr;
  const std::shared_ptr<const MeasurementContext> contexts[4] = {all_cells, exact_context,
                                                                 tables_context, tables_context};

  std::printf("a3 model, %d missions per speed (10 km, h = %.0f m): mean per mission ± 95 %% CI\n",
              missions, altitude_m);
  std::printf("| speed | way | handovers | HO failures | RLFs | ping-pongs | T_D [s] |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- |\n");
  for (const double speed_mps : {3.0, 10.0, 25.0}) {
    const PolicySpec fixed = parse_policy_spec("fixed:" + std::to_string(speed_mps));
    Tally tallies[4];
    for (int m = 0; m < missions; ++m) {
      const std::uint64_t seed = 1 + static_cast<std::uint64_t>(m);
      for (int way = 0; way < 4; ++way) {
        MissionPlan plan = make_mission_plan(scenario, seed);
        Mission mission(plan, world.power(), world.cell_ids(),
                        A3Link(contexts[way], Rng::derive_seed(seed, 0x6d656173)));
        auto policy = make_policy(fixed, plan.speeds_mps, scenario.learning, seed);
        const RewardFunction reward(scenario.learning, plan.speeds_mps, world.power());
        auto sampler = way == 3 ? world.make_sampler(altitude_m) : world.make_exact_sampler();
        tallies[way].add(run_mission(mission, *policy, reward, *sampler).summary);
      }
    }
    const char* names[4] = {"reference (all cells, exact)", "table, exact", "tables, exact link",
                            "default (tables, map)"};
    for (int way = 0; way < 4; ++way) {
      const Tally& t = tallies[way];
      std::printf("| %.0f m/s | %s | %s | %s | %s | %s | %s |\n", speed_mps, names[way],
                  mean_ci(t.ho).c_str(), mean_ci(t.hof).c_str(), mean_ci(t.rlf).c_str(),
                  mean_ci(t.pp).c_str(), mean_ci(t.td_s).c_str());
    }
  }
  return 0;
}
