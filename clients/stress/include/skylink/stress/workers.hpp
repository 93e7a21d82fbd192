// The agent processes of a stress run. Each has one participant and hosts a contiguous range
// of uav_ids; it writes worker-<index>.json and loops-<index>.bin into the output folder and
// returns a process exit code (0 unless it could not run at all).
#pragma once

#include <atomic>
#include <chrono>

#include "skylink/config/scenario.hpp"
#include "skylink/stress/stress_options.hpp"

namespace skylink::stress {

// The scenario the agents register missions from: --config (or the paper's) with the mission
// cut to --max-segments segments of the scenario's segment length.
Scenario stress_scenario(const StressOptions& options);

// Healthy agents: skylink-agent's FleetAgent with the UCB policy, timing every loop.
int run_healthy_worker(const StressOptions& options,
                       std::chrono::steady_clock::time_point run_start,
                       const std::atomic<int>& stop_signal);

// Faulty agents, one behaviour per UAV in turn: one dies after its third segment (it must
// expire), one stalls for half the command deadline every fifth segment (it must finish), one
// sends an infeasible speed before each good command (the service must drop it and go on).
int run_faulty_worker(const StressOptions& options, std::chrono::steady_clock::time_point run_start,
                      const std::atomic<int>& stop_signal);

}  // namespace skylink::stress
