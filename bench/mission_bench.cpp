// One mission of the default length (10 km, 200 segments, samples every 1 m) with UCB:
// from the radio map cache, against the exact model in the same run, and with the a3
// handover model against the ideal one.
#include <benchmark/benchmark.h>

#include "skylink/mission/mission_runner.hpp"
#include "skylink/mission/mission_world.hpp"
#include "skylink/mission/policy_spec.hpp"
#include "skylink/mission/replay_sampler.hpp"
#include "skylink/radiomap/radio_map.hpp"

namespace {

using namespace skylink;

const MissionWorld& world() {
  static const MissionWorld w{Scenario{}};
  return w;
}

// The same scenario with the radio map before the border table (radio_map.refine false):
// bilinear squares, the exact model at cell borders and hole edges.
const MissionWorld& bilinear_world() {
  static const MissionWorld w{[] {
    Scenario s;
    s.radio_map.refine = false;
    return s;
  }()};
  return w;
}

// The same scenario with a 10 m radio map.
const MissionWorld& coarse_world() {
  static const MissionWorld w{[] {
    Scenario s;
    s.radio_map.step_m = 10.0;
    return s;
  }()};
  return w;
}

// The default scenario with the a3 handover model (docs/model.md Section 10).
const MissionWorld& a3_world() {
  static const MissionWorld w{[] {
    Scenario s;
    s.link.handover.model = "a3";
    return s;
  }()};
  return w;
}

template <typename MakeSampler>
void fly(benchmark::State& state, MakeSampler make_sampler, const MissionWorld& w = world()) {
  std::uint64_t seed = 1;
  double exact = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    Mission mission = w.make_mission(seed);
    auto policy = make_policy(parse_policy_spec("ucb"), mission.plan().speeds_mps,
                              w.scenario().learning, seed);
    const RewardFunction reward(w.scenario().learning, mission.plan().speeds_mps, w.power());
    auto sampler = make_sampler(mission.plan());
    state.ResumeTiming();
    benchmark::DoNotOptimize(run_mission(mission, *policy, reward, *sampler).summary);
    if (const auto* map = dynamic_cast<const RadioMapSampler*>(sampler.get())) {
      exact += static_cast<double>(map->exact_samples());
    }
    seed = seed % 16 + 1;
  }
  // Link evaluations that fell back to the exact model, per mission.
  state.counters["exact_per_mission"] =
      benchmark::Counter(exact / static_cast<double>(state.iterations()));
}

void BM_MissionExact(benchmark::State& state) {
  fly(state, [](const MissionPlan&) { return world().make_exact_sampler(); });
}

// The default: the refined 5 m map.
void BM_MissionRadioMap(benchmark::State& state) {
  world().radio_map(world().scenario().uav.altitude_m);  // built (or loaded) before timing
  fly(state, [](const MissionPlan& plan) { return world().make_sampler(plan.altitude_m); });
}

void BM_MissionRadioMapBilinear(benchmark::State& state) {
  bilinear_world().radio_map(bilinear_world().scenario().uav.altitude_m);
  fly(state,
      [](const MissionPlan& plan) { return bilinear_world().make_sampler(plan.altitude_m); });
}

void BM_MissionRadioMap10m(benchmark::State& state) {
  coarse_world().radio_map(coarse_world().scenario().uav.altitude_m);
  fly(state, [](const MissionPlan& plan) { return coarse_world().make_sampler(plan.altitude_m); });
}

// The a3 model on the default refined map; the neighbour table is built before timing.
void BM_MissionA3(benchmark::State& state) {
  const MissionWorld& w = a3_world();
  w.radio_map(w.scenario().uav.altitude_m);
  w.measurement_context(w.scenario().uav.altitude_m);
  fly(
      state, [&w](const MissionPlan& plan) { return w.make_sampler(plan.altitude_m); }, w);
}

// What a sweep does per policy and value: replay a recorded path.
void BM_MissionReplay(benchmark::State& state) {
  std::vector<std::vector<LinkState>> paths;
  for (std::uint64_t seed = 1; seed <= 16; ++seed) {
    auto exact = world().make_exact_sampler();
    paths.push_back(record_path_states(make_mission_plan(world().scenario(), seed), *exact));
  }
  fly(state, [&](const MissionPlan& plan) {
    return std::make_unique<ReplaySampler>(paths[(plan.seed - 1) % 16]);
  });
}

}  // namespace

BENCHMARK(BM_MissionExact)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MissionRadioMap)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MissionRadioMapBilinear)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MissionRadioMap10m)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MissionA3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MissionReplay)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
