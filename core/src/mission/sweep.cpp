#include "skylink/mission/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

#include "skylink/common/csv.hpp"
#include "skylink/mission/mission_runner.hpp"
#include "skylink/mission/replay_sampler.hpp"
#include "skylink/mobility/random.hpp"

namespace skylink {
namespace {

constexpr std::size_t kBootstrapResamples = 1000;
constexpr std::uint64_t kBootstrapSeed = 0x626F6F74;  // "boot"

MissionSummary fly(const MissionWorld& world, const MissionPlan& plan, const PolicySpec& spec,
                   const LearningConfig& learning, const std::vector<LinkState>& states) {
  Mission mission = world.make_mission(plan);
  auto policy = make_policy(spec, plan.speeds_mps, learning, plan.seed);
  const RewardFunction reward(learning, plan.speeds_mps, world.power());
  ReplaySampler replay(states);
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
                  const std::vector<MissionSummary>& benchmark, const std::array<double, 4>& weights) {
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
  if (param == "beta_v") learning.beta_v = value;
  else if (param == "beta_h") learning.beta_h = value;
  else if (param == "beta_d") learning.beta_d = value;
  else if (param == "beta_p") learning.beta_p = value;
  else if (param == "c") learning.c = value;
  else throw std::invalid_argument("unknown learning parameter " + param);
}

FieldErrors validate_sweep(const SweepSpec& spec) {
  FieldErrors errors;
  const bool known = spec.param == "beta_v" || spec.param == "beta_h" || spec.param == "beta_d" ||
                     spec.param == "beta_p" || spec.param == "c";
  if (!known) errors.push_back({"--param", spec.param, "beta_v, beta_h, beta_d, beta_p or c"});
  if (spec.values.empty()) errors.push_back({"--values", "", "a comma-separated list of numbers"});
  for (double v : spec.values) {
    const bool ok = std::isfinite(v) && (spec.param == "c" ? v > 0.0 : v >= 0.0) && v <= 1e6;
    if (!ok) {
      errors.push_back({"--values", format_number(v),
                        spec.param == "c" ? "finite numbers in (0, 1e6]" : "finite numbers in [0, 1e6]"});
    }
  }
  if (spec.runs < 1 || spec.runs > 100000) {
    errors.push_back({"--runs", std::to_string(spec.runs), "[1, 100000]"});
  }
  double sum = 0.0;
  for (double w : spec.weights) {
    if (!(std::isfinite(w) && w >= 0.0)) errors.push_back({"--weights", format_number(w), "each >= 0"});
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
  std::vector<MissionSummary> benchmark(runs);
  // learner[(value * learners + policy) * runs + run]
  std::vector<MissionSummary> learner(values * learners * runs);
  std::vector<LearningConfig> learning(values, world.scenario().learning);
  for (std::size_t v = 0; v < values; ++v) set_learning_param(learning[v], spec.param, spec.values[v]);

  std::atomic<std::size_t> next{0}, done{0};
  std::mutex progress_mutex;
  std::exception_ptr failure;
  auto worker = [&] {
    try {
    auto sampler = spec.exact ? world.make_exact_sampler()
                              : world.make_sampler(world.scenario().uav.altitude_m);
    for (std::size_t r = next++; r < runs; r = next++) {
      const MissionPlan plan = make_mission_plan(world.scenario(), spec.base_seed + r);
      const std::vector<LinkState> states = record_path_states(plan, *sampler);
      benchmark[r] = fly(world, plan, benchmark_spec, world.scenario().learning, states);
      for (std::size_t v = 0; v < values; ++v) {
        for (std::size_t p = 0; p < learners; ++p) {
          learner[(v * learners + p) * runs + r] = fly(world, plan, spec.policies[p], learning[v], states);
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
  for (std::size_t v = 0; v < values; ++v) {
    result.rows.push_back(make_row(spec.values[v], "random", benchmark, benchmark, spec.weights));
    for (std::size_t p = 0; p < learners; ++p) {
      const auto first = learner.begin() + static_cast<std::ptrdiff_t>((v * learners + p) * runs);
      const std::vector<MissionSummary> runs_of(first, first + static_cast<std::ptrdiff_t>(runs));
      result.rows.push_back(make_row(spec.values[v], spec.policies[p].text, runs_of, benchmark, spec.weights));
    }
  }
  return result;
}

}  // namespace skylink
