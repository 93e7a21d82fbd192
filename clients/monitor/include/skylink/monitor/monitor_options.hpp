// The options every skylink-monitor command shares: where the fleet is (domain, partition,
// QoS file, transport) and the monitor's DDS Security identity (`monitor` by default: the
// role that reads every Skylink topic and writes none).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>

#include "skylink/agent/security_args.hpp"
#include "skylink/common/field_error.hpp"
#include "skylink/dds/participant.hpp"

namespace skylink::monitor {

inline constexpr int kExitOk = 0;
inline constexpr int kExitError = 1;         // DDS failure
inline constexpr int kExitBadInput = 2;      // bad option; every bad one is listed
inline constexpr int kExitTimedOut = 3;      // echo: nothing heard for --timeout-s
inline constexpr int kExitSignalBase = 128;  // + signal number

struct MonitorArgs {
  std::uint32_t domain = 0;
  std::string partition;
  std::string qos_file;
  bool udp_only = false;
  std::optional<std::int32_t> fleet_size;  // UAVs the readers are sized for
  agent::SecurityArgs security;
};

void add_monitor_options(CLI::App& app, MonitorArgs& args);

// Checks the options, resolves security, and returns the participant's configuration; every
// problem found is appended to `errors` (the configuration is then not to be used).
dds::ParticipantConfig participant_config(const MonitorArgs& args, FieldErrors& errors,
                                          std::string& security_line);

}  // namespace skylink::monitor
