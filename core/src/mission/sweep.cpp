#include "skylink/mission/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

#include "skylink/common/csv.hpp"
#include "skylink/config/validate_scenario.hpp"
#include "skylink/mission/mission_runner.hpp"
#include "skylink/mission/replay_sampler.hpp"
#include "skylink/mobility/random.hpp"

namespace skylink {
namespace {

constexpr std::size_t kBootstrapResamples = 1000;
constexpr std::uint64_t kBootstrapSeed = 0x626F6F74;  // "boot"

// The a3 model reads the recorded strongest states and asks `live` for the other cells.
MissionSummary fly(const MissionWorld& world, const MissionPlan& plan, const PolicySpec& spec,
                   const LearningConfig& learning, const std::vector<LinkState>& states,
                   LinkSampler& live) {
  Mission mission = world.make_mission(plan);
  auto policy = make_policy(spec, plan.speeds_mps, learning, plan.seed);
  const RewardFunction reward(learning, plan.speeds_mps, world.power());
  ReplaySampler replay(states, &live);
  return run_mission(mission, *policy, reward, replay).summary;
}

Stat stat_of(const std::vector<MissionSummary>& runs, double (*get)(const MissionSummary&)) {
  Stat s;
  const auto n = static_cast<double>(runs.size());
  for (const auto& r : runs) s.mean += get(r);
  s.mean /= n;
  double var = 0.0;
  for (const auto& r : runs) var += (get(r) - s.mean) * (get(r) - s.mean);
  if (runs.size() > 1) s.ci95 = 1.96 * std::sqrt(var / (n - 1.0) / n);
  return s;
}

SweepRow make_row(double value, const std::string& policy, const std::vector<MissionSummary>& runs,
                  const std::vector<MissionSummary>& benchmark,
                  const std::array<double, 4>& weights) {
  SweepRow row;
  row.value = value;
  row.policy = policy;
  row.speed_mps = stat_of(runs, [](const MissionSummary& s) { return s.mean_speed_mps; });
  row.travel_time_s = stat_of(runs, [](const MissionSummary& s) { return s.travel_time_s; });
  row.mean_power_W = stat_of(runs, [](const MissionSummary& s) { return s.mean_power_W; });
  row.disconnected_s = stat_of(runs, [](const MissionSummary& s) { return s.disconnected_s; });
  row.ho_rate_per_s = stat_of(runs, [](const MissionSummary& s) { return s.ho_rate_per_s; });
  row.ho_rate_per_km = stat_of(runs, [](const MissionSummary& s) { return s.ho_rate_per_km; });
  row.energy_J = stat_of(runs, [](const MissionSummary& s) { return s.energy_J; });
  row.ho_failures = stat_of(runs, [](const MissionSummary& s) { return double(s.ho_failures); });
  row.rlfs = stat_of(runs, [](const MissionSummary& s) { return double(s.rlfs); });
  row.ping_pongs = stat_of(runs, [](const MissionSummary& s) { return double(s.ping_pongs); });
  row.interruption_s = stat_of(runs, [](const MissionSummary& s) { return s.interruption_s; });
  row.f = objective_f(mean_indicators(runs), mean_indicators(benchmark), weights);
  // Paired bootstrap: resample run indices, recompute both means on the same resample.
  Rng rng(kBootstrapSeed);
  std::vector<double> fs;
  fs.reserve(kBootstrapResamples);
  std::vector<MissionSummary> a(runs.size()), b(runs.size());
  for (std::size_t k = 0; k < kBootstrapResamples; ++k) {
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const std::size_t j = rng.uniform_index(runs.size());
      a[i] = runs[j];
      b[i] = benchmark[j];
    }
    fs.push_back(objective_f(mean_indicators(a), mean_indicators(b), weights));
  }
  std::sort(fs.begin(), fs.end());
  row.f_lo = fs[static_cast<std::size_t>(0.025 * (kBootstrapResamples - 1))];
  row.f_hi = fs[static_cast<std::size_t>(0.975 * (kBootstrapResamples - 1))];
  return row;
}

}  // namespace

void set_learning_param(LearningConfig& learning, const std::string& param, double value) {
  if (param == "beta_v")
    learning.beta_v = value;
  else if (param == "beta_h")
    learning.beta_h = value;
  else if (param == "beta_d")
    learning.beta_d = value;
  else if (param == "beta_p")
    learning.beta_p = value;
  else if (param == "beta_hof")
    learning.beta_hof = value;
  else if (param == "beta_pp")
    learning.beta_pp = value;
  else if (param == "c")
    learning.c = value;
  else
    throw std::invalid_argument("unknown learning parameter " + param);
}

const std::vector<std::string>& sweep_scenario_params() {
  static const std::vector<std::string> params{"uav.altitude_m",
                                               "uav.v_max_mps",
                                               "uav.v_step_mps",
                                               "link.handover_hysteresis_dB",
                                               "link.handover.time_to_trigger_s",
                                               "link.handover.hysteresis_dB",
                                               "link.handover.a3_offset_dB"};
  return params;
}

void set_scenario_param(Scenario& scenario, const std::string& param, double value) {
  if (param == "uav.altitude_m")
    scenario.uav.altitude_m = value;
  else if (param == "uav.v_max_mps")
    scenario.uav.v_max_mps = value;
  else if (param == "uav.v_step_mps")
    scenario.uav.v_step_mps = value;
  else if (param == "link.handover_hysteresis_dB")
    scenario.link.handover_hysteresis_dB = value;
  else if (param == "link.handover.time_to_trigger_s")
    scenario.link.handover.time_to_trigger_s = value;
  else if (param == "link.handover.hysteresis_dB")
    scenario.link.handover.hysteresis_dB = value;
  else if (param == "link.handover.a3_offset_dB")
    scenario.link.handover.a3_offset_dB = value;
  else
    throw std::invalid_argument("unknown scenario parameter " + param);
}

FieldErrors validate_sweep(const SweepSpec& spec, const Scenario& scenario) {
  FieldErrors errors;
  const auto& scenario_params = sweep_scenario_params();
  const bool learning_param = spec.param == "beta_v" || spec.param == "beta_h" ||
                              spec.param == "beta_d" || spec.param == "beta_p" ||
                              spec.param == "beta_hof" || spec.param == "beta_pp" ||
                              spec.param == "c";
  const bool scenario_param = std::find(scenario_params.begin(), scenario_params.end(),
                                        spec.param) != scenario_params.end();
  if (!learning_param && !scenario_param) {
    std::string allowed = "beta_v, beta_h, beta_d, beta_p, beta_hof, beta_pp, c";
    for (const auto& p : scenario_params) allowed += ", " + p;
    errors.push_back({"--param", spec.param, allowed});
  }
  if (spec.values.empty()) errors.push_back({"--values", "", "a comma-separated list of numbers"});
  // A parameter the scenario's handover model does not read would give identical rows.
  const bool a3 = scenario.link.handover.model == "a3";
  const bool a3_only = spec.param.rfind("link.handover.", 0) == 0 || spec.param == "beta_hof" ||
                       spec.param == "beta_pp";
  if (a3_only && !a3) {
    errors.push_back({"--param", spec.param,
                      "a parameter the scenario's model reads: " + spec.param +
                          " needs link.handover.model a3"});
  }
  if (spec.param == "link.handover_hysteresis_dB" && a3) {
    errors.push_back({"--param", spec.param,
                      "a parameter the scenario's model reads: with link.handover.model a3 "
                      "the hysteresis is link.handover.hysteresis_dB"});
  }
  if (scenario_param) {
    // Each value must make a valid scenario; the error names the key and its range.
    for (double v : spec.values) {
      Scenario s = scenario;
      set_scenario_param(s, spec.param, v);
      for (FieldError e : validate_scenario(s)) {
        e.field = "--values (" + e.field + ")";
        errors.push_back(std::move(e));
      }
    }
  }
  for (double v : learning_param ? spec.values : std::vector<double>{}) {
    const bool ok = std::isfinite(v) && (spec.param == "c" ? v > 0.0 : v >= 0.0) && v <= 1e6;
    if (!ok) {
      errors.push_back(
          {"--values", format_number(v),
           spec.param == "c" ? "finite numbers in (0, 1e6]" : "finite numbers in [0, 1e6]"});
    }
  }
  if (spec.runs < 1 || spec.runs > 100000) {
    errors.push_back({"--runs", std::to_string(spec.runs), "[1, 100000]"});
  }
  double sum = 0.0;
  for (double w : spec.weights) {
    if (!(std::isfinite(w) && w >= 0.0))
      errors.push_back({"--weights", format_number(w), "each >= 0"});
    sum += w;
  }
  if (std::abs(sum - 1.0) > 1e-9) {
    errors.push_back({"--weights", "sum " + format_number(sum), "four weights summing to 1"});
  }
  if (spec.threads < 1 || spec.threads > 256) {
    errors.push_back({"--threads", std::to_string(spec.threads), "[1, 256]"});
  }
  return errors;
}

SweepResult run_sweep(const MissionWorld& world, const SweepSpec& spec,
                      const std::function<void(std::size_t, std::size_t)>& progress) {
  const PolicySpec benchmark_spec = parse_policy_spec("random");
  const std::size_t runs = spec.runs, values = spec.values.size(), learners = spec.policies.size();
  const auto& scenario_params = sweep_scenario_params();
  const bool per_value_world = std::find(scenario_params.begin(), scenario_params.end(),
                                         spec.param) != scenario_params.end();
  // A learning parameter keeps the world and its benchmark; a scenario parameter makes one
  // world (and one benchmark) per value.
  std::vector<std::unique_ptr<MissionWorld>> own_worlds;
  std::vector<const MissionWorld*> worlds(values, &world);
  std::vector<LearningConfig> learning(values, world.scenario().learning);
  for (std::size_t v = 0; v < values; ++v) {
    if (per_value_world) {
      Scenario s = world.scenario();
      set_scenario_param(s, spec.param, spec.values[v]);
      own_worlds.push_back(std::make_unique<MissionWorld>(s));
      worlds[v] = own_worlds.back().get();
    } else {
      set_learning_param(learning[v], spec.param, spec.values[v]);
    }
  }
  const std::size_t benchmarks = per_value_world ? values : 1;
  std::vector<MissionSummary> benchmark(benchmarks * runs);  // [b * runs + run]
  // learner[(value * learners + policy) * runs + run]
  std::vector<MissionSummary> learner(values * learners * runs);

  std::atomic<std::size_t> next{0}, done{0};
  std::mutex progress_mutex;
  std::exception_ptr failure;
  auto worker = [&] {
    try {
      std::vector<std::unique_ptr<LinkSampler>> samplers(benchmarks);
      for (std::size_t r = next++; r < runs; r = next++) {
        for (std::size_t b = 0; b < benchmarks; ++b) {
          const MissionWorld& w = *worlds[b];
          auto& sampler = samplers[b];
          if (!sampler) {
            sampler =
                spec.exact ? w.make_exact_sampler() : w.make_sampler(w.scenario().uav.altitude_m);
          }
          const MissionPlan plan = make_mission_plan(w.scenario(), spec.base_seed + r);
          const bool a3 = w.scenario().link.handover.model == "a3";
          const std::vector<LinkState> states = record_path_states(plan, *sampler, a3);
          benchmark[b * runs + r] =
              fly(w, plan, benchmark_spec, w.scenario().learning, states, *sampler);
          for (std::size_t v = per_value_world ? b : 0; v < (per_value_world ? b + 1 : values);
               ++v) {
            for (std::size_t p = 0; p < learners; ++p) {
              learner[(v * learners + p) * runs + r] =
                  fly(w, plan, spec.policies[p], learning[v], states, *sampler);
            }
          }
        }
        const std::size_t total_done = ++done;
        if (progress) {
          std::lock_guard lock(progress_mutex);
          progress(total_done, runs);
        }
      }
    } catch (...) {
      std::lock_guard lock(progress_mutex);
      if (!failure) failure = std::current_exception();
      next = runs;  // the other workers stop after their current run
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < std::max(spec.threads, 1u); ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);

  SweepResult result;
  result.spec = spec;
  auto add_runs = [&](double value, const std::string& policy, const MissionSummary* first) {
    for (std::size_t r = 0; r < runs; ++r) {
      result.runs.push_back({value, policy, r, spec.base_seed + r, first[r]});
    }
  };
  for (std::size_t v = 0; v < values; ++v) {
    const auto bench_first =
        benchmark.begin() + static_cast<std::ptrdiff_t>((per_value_world ? v : 0) * runs);
    const std::vector<MissionSummary> bench(bench_first,
                                            bench_first + static_cast<std::ptrdiff_t>(runs));
    result.rows.push_back(make_row(spec.values[v], "random", bench, bench, spec.weights));
    add_runs(spec.values[v], "random", bench.data());
    for (std::size_t p = 0; p < learners; ++p) {
      const auto first = learner.begin() + static_cast<std::ptrdiff_t>((v * learners + p) * runs);
      const std::vector<MissionSummary> runs_of(first, first + static_cast<std::ptrdiff_t>(runs));
      result.rows.push_back(
          make_row(spec.values[v], spec.policies[p].text, runs_of, bench, spec.weights));
      add_runs(spec.values[v], spec.policies[p].text, runs_of.data());
    }
  }
  return result;
}

}  // namespace skylink
