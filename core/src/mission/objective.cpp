#include "skylink/mission/objective.hpp"

#include <limits>

namespace skylink {

IndicatorMeans mean_indicators(const std::vector<MissionSummary>& runs) {
  IndicatorMeans m;
  if (runs.empty()) return m;
  for (const MissionSummary& s : runs) {
    m.travel_time_s += s.travel_time_s;
    m.mean_power_W += s.mean_power_W;
    m.disconnected_s += s.disconnected_s;
    m.ho_rate_per_s += s.ho_rate_per_s;
  }
  const auto n = static_cast<double>(runs.size());
  m.travel_time_s /= n;
  m.mean_power_W /= n;
  m.disconnected_s /= n;
  m.ho_rate_per_s /= n;
  return m;
}

double indicator_ratio(double value, double benchmark) {
  if (benchmark == 0.0) return value == 0.0 ? 1.0 : std::numeric_limits<double>::infinity();
  return value / benchmark;
}

double objective_f(const IndicatorMeans& policy, const IndicatorMeans& benchmark,
                   const std::array<double, 4>& weights) {
  const double ratios[4] = {indicator_ratio(policy.travel_time_s, benchmark.travel_time_s),
                            indicator_ratio(policy.mean_power_W, benchmark.mean_power_W),
                            indicator_ratio(policy.disconnected_s, benchmark.disconnected_s),
                            indicator_ratio(policy.ho_rate_per_s, benchmark.ho_rate_per_s)};
  // Divided by the sum of the weights: that sum is 1 up to rounding, and with every ratio 1
  // (the benchmark against itself) numerator and denominator are then the same sum, so the
  // benchmark gets f = 1 exactly whatever the weights.
  double f = 0.0, weight_sum = 0.0;
  for (int i = 0; i < 4; ++i) {
    if (weights[i] == 0.0) continue;  // a PI with weight 0 drops out, even an infinite ratio
    f += weights[i] * ratios[i];
    weight_sum += weights[i];
  }
  return weight_sum > 0.0 ? f / weight_sum : 0.0;
}

}  // namespace skylink
