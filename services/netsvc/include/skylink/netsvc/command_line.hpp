// skylink-netsvc's command line (CLI11): the scenario file, the service file, and one flag per
// service key, which overrides the file. resolve_config() merges them in that order.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>

#include "skylink/netsvc/service_config.hpp"

namespace skylink::netsvc {

struct CommandLine {
  std::string scenario_file;        // --config; "" = the embedded paper scenario
  std::string service_config_file;  // --service-config; "" = the defaults
  std::string log_level = "info";   // --log-level
  bool print_config = false;        // --print-config: print the effective config and exit

  // One per service key; unset = the file's value (or the default).
  std::optional<std::uint32_t> domain_id;
  std::optional<std::string> qos_file;
  std::optional<std::string> partition;
  std::optional<std::string> shard_uav_ids;
  bool udp_only = false;
  bool standby = false;
  bool resume = false;
  std::optional<std::string> clock;
  std::optional<double> time_scale;
  std::optional<double> command_deadline_s;
  std::optional<double> done_linger_s;
  std::optional<int> worker_threads;
  std::optional<int> max_uavs;
  std::optional<double> summary_period_s;
  std::optional<std::string> metrics_listen;
  std::optional<std::string> security_dir;   // --security-dir: a scripts/make-pki.sh folder
  std::string security_identity = "netsvc";  // --security-identity: whose files in it
};

void add_command_line(CLI::App& app, CommandLine& command_line);

// The scenario (load_valid_scenario, or the embedded paper scenario), the service section
// (file, then flags), validated. Throws InputError listing every bad field.
NetsvcConfig resolve_config(const CommandLine& command_line);

}  // namespace skylink::netsvc
