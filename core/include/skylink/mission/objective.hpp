// The paper's overall objective (Section V):
//   f = a1 T/T^B + a2 P/P^B + a3 T_D/T_D^B + a4 R_H/R_H^B
// with the means of a policy over runs against the benchmark's means over the same runs
// (common random numbers: the same seeds fly the same paths). f = 1 for the benchmark.
#pragma once

#include <array>
#include <vector>

#include "skylink/mission/mission.hpp"

namespace skylink {

struct IndicatorMeans {
  double travel_time_s = 0.0;   // T_tr
  double mean_power_W = 0.0;    // P_u
  double disconnected_s = 0.0;  // T_D
  double ho_rate_per_s = 0.0;   // R_H
};

IndicatorMeans mean_indicators(const std::vector<MissionSummary>& runs);

// A ratio x / x^B with 0/0 taken as 1 (both never disconnect, say) and x/0 as +inf.
double indicator_ratio(double value, double benchmark);

double objective_f(const IndicatorMeans& policy, const IndicatorMeans& benchmark,
                   const std::array<double, 4>& weights);

}  // namespace skylink
