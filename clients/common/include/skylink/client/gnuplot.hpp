// Runs gnuplot (pngcairo) on a script written next to the plot, so that a user can edit
// and re-run it. Returns false, with a logged reason, when gnuplot is missing or fails.
#pragma once

#include <string>

namespace skylink::client {

bool run_gnuplot(const std::string& script_path);

// Writes `script` to script_path and runs it.
bool write_and_run_gnuplot(const std::string& script_path, const std::string& script);

}  // namespace skylink::client
