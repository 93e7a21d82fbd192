// Parameter sweeps of the paper's Fig. 3-6: each value of one parameter, each policy, over
// the same N trajectories (common random numbers), against the random benchmark on those
// trajectories. Run r flies seed base_seed + r under every policy. The parameter is a
// learning one (beta_v, beta_h, beta_d, beta_p, c: one benchmark serves every value) or a
// scenario one (sweep_scenario_params(): each value is its own scenario, with its own
// benchmark).
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "skylink/common/field_error.hpp"
#include "skylink/mission/mission_world.hpp"
#include "skylink/mission/objective.hpp"
#include "skylink/mission/policy_spec.hpp"

namespace skylink {

struct SweepSpec {
  std::string param;  // a learning parameter or one of sweep_scenario_params()
  std::vector<double> values;
  std::size_t runs = 100;
  std::vector<PolicySpec> policies;  // the learners; the random benchmark is always flown
  std::array<double, 4> weights{0.25, 0.25, 0.25, 0.25};
  unsigned threads = 1;
  std::uint64_t base_seed = 1;
  bool exact = false;  // true: the exact model for every path; false: world.make_sampler()
};

// The scenario keys a sweep can vary: altitude, the speed set's top and step, and the
// handover parameters of both models.
const std::vector<std::string>& sweep_scenario_params();

// Every field of SweepSpec against its range, with the names of the CLI options; a scenario
// parameter's values are checked as that key of `scenario` (validate_scenario()).
FieldErrors validate_sweep(const SweepSpec& spec, const Scenario& scenario);

struct Stat {
  double mean = 0.0;
  double ci95 = 0.0;  // half width, 1.96 standard errors over runs
};

struct SweepRow {
  double value = 0.0;
  std::string policy;
  Stat speed_mps, travel_time_s, mean_power_W, disconnected_s, ho_rate_per_s, ho_rate_per_km,
      energy_J;
  // The a3 handover model's events per mission (0 with the ideal model).
  Stat ho_failures, rlfs, ping_pongs, interruption_s;
  double f = 1.0;
  double f_lo = 1.0;  // 95 % paired-bootstrap interval of f over runs
  double f_hi = 1.0;
};

// One mission of a sweep.
struct SweepRun {
  double value = 0.0;
  std::string policy;
  std::size_t run = 0;
  std::uint64_t seed = 0;
  MissionSummary summary;
};

struct SweepResult {
  SweepSpec spec;
  std::vector<SweepRow> rows;  // by value, then benchmark first, then the learners in order
  std::vector<SweepRun> runs;  // every mission, in the order of rows, then by run
};

// progress(done_runs, total_runs) is called from one thread at a time.
SweepResult run_sweep(const MissionWorld& world, const SweepSpec& spec,
                      const std::function<void(std::size_t, std::size_t)>& progress = {});

// Sets learning.<param> = value; throws std::invalid_argument on an unknown param.
void set_learning_param(LearningConfig& learning, const std::string& param, double value);

// Sets a sweep_scenario_params() key; throws std::invalid_argument on another name.
void set_scenario_param(Scenario& scenario, const std::string& param, double value);

}  // namespace skylink
