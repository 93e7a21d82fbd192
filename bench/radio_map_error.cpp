// Error of the radio map cache against the exact model, sample by sample, on the same paths:
// serving-cell mismatches, missed or spurious handovers, connectivity flips, rate error;
// for the refined map (radio_map.refine, the default) and the bilinear one before it.
//   radio_map_error [missions] [step_m ...]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "skylink/mission/mission_world.hpp"
#include "skylink/mission/replay_sampler.hpp"
#include "skylink/radiomap/radio_map.hpp"

using namespace skylink;

namespace {

std::size_t handovers(const std::vector<LinkState>& s) {
  std::size_t n = 0;
  for (std::size_t k = 1; k < s.size(); ++k) n += s[k].serving != s[k - 1].serving ? 1 : 0;
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  const int missions = argc > 1 ? std::atoi(argv[1]) : 50;
  std::vector<double> steps;
  for (int i = 2; i < argc; ++i) steps.push_back(std::atof(argv[i]));
  if (steps.empty()) steps = {10.0, 5.0};
  std::printf("missions=%d (10 km, 1 m sampling, h=150 m), exact model as reference\n", missions);
  std::printf("%7s %8s %9s %9s %12s %9s %9s %10s %14s %14s %9s\n", "step_m", "map", "exact_%",
              "border_%", "serving_diff", "HO_exact", "HO_map", "link_flips", "rate_rel_mean",
              "rate_rel_max", "map_MB");
  for (double step : steps) {
    for (bool refine : {false, true}) {
      Scenario scenario;
      scenario.radio_map.step_m = step;
      scenario.radio_map.refine = refine;
      const MissionWorld world(scenario);
      std::size_t samples = 0, serving_diff = 0, flips = 0, ho_exact = 0, ho_map = 0;
      double rel_sum = 0.0, rel_max = 0.0;
      std::size_t exact_used = 0, border_used = 0;
      for (int seed = 1; seed <= missions; ++seed) {
        const MissionPlan plan = make_mission_plan(scenario, static_cast<std::uint64_t>(seed));
        auto exact = world.make_exact_sampler();
        RadioMapSampler map(world.radio_map(plan.altitude_m), world.link_model(), 0.0);
        const auto a = record_path_states(plan, *exact);
        const auto b = record_path_states(plan, map);
        exact_used += map.exact_samples();
        border_used += map.border_samples();
        for (std::size_t k = 0; k < a.size(); ++k) {
          serving_diff += a[k].serving != b[k].serving ? 1 : 0;
          flips += a[k].disconnected != b[k].disconnected ? 1 : 0;
          const double rel = std::abs(b[k].rate_bps - a[k].rate_bps) / a[k].rate_bps;
          rel_sum += rel;
          rel_max = std::max(rel_max, rel);
        }
        samples += a.size();
        ho_exact += handovers(a);
        ho_map += handovers(b);
      }
      std::printf("%7.1f %8s %9.3f %9.2f %12zu %9zu %9zu %10zu %14.3e %14.3e %9.1f\n", step,
                  refine ? "refined" : "bilinear",
                  100.0 * static_cast<double>(exact_used) / static_cast<double>(samples),
                  100.0 * static_cast<double>(border_used) / static_cast<double>(samples),
                  serving_diff, ho_exact, ho_map, flips, rel_sum / static_cast<double>(samples),
                  rel_max, static_cast<double>(world.radio_map(150.0)->memory_bytes()) / 1e6);
    }
  }
  return 0;
}
