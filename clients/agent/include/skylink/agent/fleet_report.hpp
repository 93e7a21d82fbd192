// The fleet report: a learner fleet against a benchmark fleet flown on the same trajectories
// (common random numbers: UAVs are matched by rd_seed), with the mean PIs of each and the
// paper's objective f (Section V; core's mean_indicators and objective_f).
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "skylink/mission/objective.hpp"

namespace skylink::agent {

// The done UAVs of one skylink-agent output folder, by rd_seed.
struct FleetRuns {
  std::string dir;
  std::string policy;                               // from the summaries ("" if none)
  std::map<std::uint64_t, MissionSummary> by_seed;  // T_tr, P, T_D, R_H and the rest
  std::size_t duplicate_seeds = 0;                  // later UAVs with a seed already read
};

// Reads every <dir>/uav-*/summary.json. Throws std::runtime_error naming the folder or file
// when the folder is missing, a summary cannot be parsed or lacks a field.
FleetRuns read_fleet_runs(const std::string& dir);

struct FleetComparison {
  std::string learner_policy, benchmark_policy;
  std::size_t matched = 0;  // seeds flown by both
  std::size_t learner_only = 0, benchmark_only = 0;
  IndicatorMeans learner, benchmark;  // over the matched seeds
  std::array<double, 4> ratios{};     // learner / benchmark: T_tr, P, T_D, R_H
  std::array<double, 4> weights{};    // a_1..a_4
  double f = 1.0;                     // objective_f(learner, benchmark, weights)
};

// Throws std::runtime_error when no seed is in both.
FleetComparison compare_fleets(const FleetRuns& learner, const FleetRuns& benchmark,
                               const std::array<double, 4>& weights);

// "0.25,0.25,0.25,0.25": four finite weights >= 0 summing to 1 (within 1e-9), refused as
// `skylink sweep --weights` refuses them. Throws InputError naming field, value and rule.
std::array<double, 4> parse_weights(const std::string& text, const std::string& field);

std::string format_comparison(const FleetComparison& c);  // the table that is printed
nlohmann::json comparison_json(const FleetComparison& c);
void write_comparison_csv(const std::string& path, const FleetComparison& c);

// <dir>/fleet_report.{dat,gp,png}: the four PIs of each fleet normalised by the benchmark's.
// False (logged) when gnuplot is missing or fails.
bool plot_comparison(const FleetComparison& c, const std::string& dir);

}  // namespace skylink::agent
