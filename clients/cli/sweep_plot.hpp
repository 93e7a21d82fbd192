// The figure of one sweep in the layout of the paper's Fig. 3-6: speed, T_tr, power, T_D,
// HO rate and f against the swept parameter, each learner with its 95 % interval and the
// random benchmark as a line.
#pragma once

#include <string>

#include "skylink/mission/sweep.hpp"

namespace skylink::cli {

// Reads the sweep.csv in dir and writes sweep.png next to it.
bool plot_sweep(const SweepResult& result, const std::string& dir);

}  // namespace skylink::cli
