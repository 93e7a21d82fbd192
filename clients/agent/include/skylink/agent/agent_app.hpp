// skylink-agent as a function: the command-line options, and the run from options to exit code
// (main.cpp adds only logging and signals).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "skylink/agent/agent_profile.hpp"
#include "skylink/agent/fleet_agent.hpp"
#include "skylink/agent/security_args.hpp"

namespace skylink::agent {

// Exit codes of skylink-agent (docs/dds.md, "Agents").
inline constexpr int kExitOk = 0;        // every UAV done
inline constexpr int kExitError = 1;     // DDS or file failure
inline constexpr int kExitBadInput = 2;  // bad option or scenario; every bad field is listed
inline constexpr int kExitTimedOut = 3;  // some UAV heard nothing from the service for --timeout-s
inline constexpr int kExitUavsFailed = 4;    // some UAV was rejected, expired or broke off
inline constexpr int kExitSignalBase = 128;  // + signal number: 130 SIGINT, 143 SIGTERM

struct AgentArgs {
  std::string uavs;  // "1-500", "1-10,20,30-40"
  std::string config;
  std::string policy = "ucb";
  std::optional<std::uint64_t> seed_base;  // default: the scenario's mission.seed
  LearningOverrides learning;
  std::uint32_t domain = 0;
  std::string qos_file;   // "" = the QoS compiled in
  std::string partition;  // "" = the default partition
  // The participant name the agent announces: the identity the service's uav_id allocation
  // (service.uav_id_owners) binds uav_ids to.
  std::string identity = "skylink-agent";
  bool udp_only = false;  // UDPv4 only, no shared memory
  // The speed_command writer keeps each flight's commands, so that a restarted or standby
  // service with service.resume flies them again (QosOverrides::command_history).
  bool keep_commands = false;
  SecurityArgs security;  // DDS Security; off unless a folder or a file is given
  std::string out;
  double timeout_s = 60.0;
  bool progress = false;
  // "per-uav" (the keyed per-UAV topics) or "batch" (docs/dds.md, "Batched delivery").
  std::string delivery = "per-uav";
  std::optional<std::uint32_t> batch_id;  // batch only; default: the process id
};

// The batch_id of a batch agent: --batch-id, else the process id (never 0, and unique among
// the processes of one host; agents on several hosts may share an id, their participants
// still keep their batches apart).
std::uint32_t effective_batch_id(const AgentArgs& args);

void add_agent_options(CLI::App& app, AgentArgs& args);

// Builds the profile and the fleet, flies it and writes the outputs. `on_fleet` is called with
// the fleet once it exists and with nullptr before it is destroyed (for a signal handler's
// stop()). Returns one of the exit codes above.
int run_agent(const AgentArgs& args, const std::function<void(FleetAgent*)>& on_fleet = {});

}  // namespace skylink::agent
