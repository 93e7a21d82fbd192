// The bandit's action set, Sky Limits paper Section IV-A.
#include "skylink/mobility/speed_set.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace skylink {

std::vector<double> make_speed_set(double v_min_mps, double v_max_mps, double dv_mps) {
  if (!std::isfinite(v_min_mps) || !std::isfinite(v_max_mps) || !std::isfinite(dv_mps) ||
      dv_mps <= 0.0 || v_min_mps > v_max_mps) {
    throw std::invalid_argument(
        "make_speed_set: need finite v_min <= v_max and dv > 0, got v_min=" +
        std::to_string(v_min_mps) + " v_max=" + std::to_string(v_max_mps) +
        " dv=" + std::to_string(dv_mps));
  }
  constexpr double kSlack_mps = 1e-9;  // so that v_max itself is in the set despite rounding
  std::vector<double> speeds;
  for (long k = 0;; ++k) {
    const double v = v_min_mps + static_cast<double>(k) * dv_mps;
    if (v > v_max_mps + kSlack_mps) break;
    speeds.push_back(v);
  }
  return speeds;
}

}  // namespace skylink
