// The coordinator of a stress run: it warms the radio map cache, starts --shards
// skylink-netsvc processes (shard i with SKYLINK_STRESS_SHARD=i in its environment) and the
// agent processes (this program with --worker), bounds the run by --duration-s, collects the
// processes' results and writes the report. Exit code 0 = the run passed, 1 = it ran and
// something was lost or wrong (listed), 2 = bad options, 3 = it could not run.
#pragma once

#include <atomic>
#include <string>

#include "skylink/stress/stress_options.hpp"

namespace skylink::stress {

inline constexpr int kExitPass = 0;
inline constexpr int kExitProblems = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitCannotRun = 3;

int run_coordinator(StressOptions options, const std::string& self_path,
                    const std::atomic<int>& stop_signal);

// skylink-netsvc for --service "": next to this program (an install), else in the build tree
// (../../services/netsvc/ from clients/stress/). Throws std::runtime_error if none exists.
std::string find_service_binary(const StressOptions& options, const std::string& self_path);

}  // namespace skylink::stress
