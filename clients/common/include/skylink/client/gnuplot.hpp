// Runs gnuplot (pngcairo) on a script written next to the plot, so that a user can edit
// and re-run it. gnuplot is started without a shell, in the script's folder (scripts name
// their files relative to it), with its messages on stderr. A missing gnuplot and a failing
// one are logged apart: "not installed" with how to install it, or "failed" with its exit code.
#pragma once

#include <string>

namespace skylink::client {

enum class PlotResult {
  drawn,
  no_gnuplot,  // no gnuplot on PATH
  failed,      // gnuplot could not be run or exited non-zero (its messages are above)
};

// Runs the script x.gp, which draws x.png. Unless drawn, x.png is removed: a failing gnuplot
// leaves a blank one, and a former run's would not show the new data.
PlotResult run_gnuplot(const std::string& script_path);

// Writes `script` to script_path and runs it; true when the plot is drawn.
bool write_and_run_gnuplot(const std::string& script_path, const std::string& script);

}  // namespace skylink::client
