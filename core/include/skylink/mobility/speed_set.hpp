// The bandit's action set of the Sky Limits paper, Section IV-A:
// V = {V_min, V_min + dV, ..., V_max}.
#pragma once

#include <vector>

namespace skylink {

// {v_min + k dv : k = 0, 1, ...} up to v_max + 1e-9; each value is computed as v_min + k dv,
// never by repeated addition. Throws std::invalid_argument unless the inputs are finite,
// dv > 0 and v_min <= v_max.
std::vector<double> make_speed_set(double v_min_mps, double v_max_mps, double dv_mps);

}  // namespace skylink
