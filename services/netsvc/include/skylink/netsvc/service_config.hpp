// The service section of skylink-netsvc's configuration: plain structs with defaults, a YAML
// reader that reports unknown keys and wrong types, and a validator that names the field, the
// value and the allowed range (deploy/config/netsvc.yaml documents every key).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "skylink/common/field_error.hpp"
#include "skylink/config/scenario.hpp"
#include "skylink/dds/security.hpp"
#include "skylink/netsvc/uav_id_owners.hpp"

namespace skylink::netsvc {

// Defaults of the registration bounds (deploy/config/netsvc.yaml says why).
inline constexpr std::uint32_t kDefaultMaxPathVertices = 4096;
inline constexpr std::uint32_t kDefaultMaxSegmentSamples = 5000;

// lockstep: a segment is flown and its KPI published as soon as its command arrives.
// realtime: the KPI is published duration_s * time_scale seconds (wall) after the command.
enum class ClockMode : std::uint8_t { lockstep, realtime };

const char* clock_name(ClockMode clock);

// primary: speaks for its shard (statuses and KPIs) from the start.
// standby: follows every registration and command of its shard and flies the same missions
// without writing, until no other service speaks for the shard (the primary's participant
// lease ran out); then it takes the flights over (docs/dds.md, "Hot standby").
enum class ServiceRole : std::uint8_t { primary, standby };

const char* role_name(ServiceRole role);

// 10^7 vertices, ~400 MB of trajectories: 26 times a full fleet (max_uavs) of the paper's
// missions (38 vertices each).
inline constexpr std::uint64_t kDefaultMaxLivePathVertices = 10'000'000;

struct ServiceConfig {
  std::uint32_t domain_id = 0;  // DDS domain; 0..232 with the default port mapping
  std::string qos_file;         // Fast DDS profiles XML; "" = the embedded skylink_qos.xml
  std::string partition;        // DDS partition; "" = the default partition
  // The uav_ids this instance serves, e.g. "1-5000" or "1-100,200"; "" = all. Shards of one
  // fleet split the ids between them (content filters on registration and speed_command).
  std::string shard_uav_ids;
  bool udp_only = false;  // UDPv4 only, no shared memory (hosts in network namespaces)
  ClockMode clock = ClockMode::lockstep;
  ServiceRole role = ServiceRole::primary;
  // Resume: the command reader asks for the agents' kept command histories
  // (TRANSIENT_LOCAL), so a restarted service, or a standby that starts late, flies every
  // live flight again to where it is. Agents must keep their commands (skylink-agent
  // --keep-commands): a VOLATILE command writer does not match such a reader.
  bool resume = false;
  double time_scale = 1.0;           // realtime: wall seconds per simulated second
  double command_deadline_s = 10.0;  // a live UAV with no valid command this long expires
  double done_linger_s = 5.0;        // finished UAVs keep their instances this long
  int worker_threads = 0;            // segment workers; 0 = one per core
  int max_uavs = 10'000;             // live UAVs (registered or flying) at most
  double summary_period_s = 5.0;     // periodic summary line; 0 = none
  // Prometheus endpoint, ADDRESS:PORT (GET /metrics; port 0 = any free one); "" = none.
  std::string metrics_listen;
  // Bounds on one registration (registration_check.hpp): the trajectory's vertices (its
  // memory for the whole flight) and the link samples of one segment (one command's compute).
  std::uint32_t max_path_vertices = kDefaultMaxPathVertices;
  std::uint32_t max_segment_samples = kDefaultMaxSegmentSamples;
  // With radio_map.enabled: the altitudes served, each with a radio map built at configure;
  // empty = the scenario's uav.altitude_m only. Ignored without the radio map.
  std::vector<double> altitudes_m;
  // Bounds over all live UAVs: the live UAVs one participant may hold (0 = max_uavs), so one
  // participant cannot take the capacity from the others, and the trajectory vertices of all
  // live missions together (their memory).
  int max_uavs_per_participant = 0;
  std::uint64_t max_live_path_vertices = kDefaultMaxLivePathVertices;
  // Which identity (participant name) may register which uav_ids; empty = anyone any
  // (uav_id_owners.hpp).
  std::vector<UavIdAllocation> uav_id_owners;
  // DDS Security (service.security.*): off by default, a localhost run; on in every file
  // under deploy/. Enabled: the six files are checked when the configuration is validated.
  dds::SecurityConfig security;
};

// Ranges (also in deploy/config/netsvc.yaml).
inline constexpr std::uint32_t kMaxDomainId = 232;  // RTPS 2.2 Section 9.6.1.1 port mapping
inline constexpr double kMaxTimeScale = 1e6;
inline constexpr double kMaxDuration_s = 86'400.0;
inline constexpr int kMaxWorkerThreads = 1024;
inline constexpr int kMaxUavs = 1'000'000;
// Room for an RD path of a few legs: its vertex bound is 4, plus 3 a leg, plus the area term.
inline constexpr std::uint32_t kMinPathVertices = 16;
inline constexpr std::uint32_t kMaxPathVertices = 1'000'000;
inline constexpr std::uint32_t kMaxSegmentSamples = 1'000'000;
inline constexpr std::uint64_t kMaxLivePathVertices = 1'000'000'000;
inline constexpr std::size_t kMaxAltitudes = 16;  // radio maps held: 83 MB each for the paper

// Every field against its range; all errors at once. Field names are "service.<key>".
FieldErrors validate_service_config(const ServiceConfig& config);

struct ServiceConfigLoad {
  ServiceConfig config;  // meaningful when errors is empty
  FieldErrors errors;
};

// Reads a YAML document with one top-level map `service:`; keys missing keep their defaults.
// Unknown keys (top level or inside service) and values of the wrong type are errors.
// Ranges are validate_service_config's job.
ServiceConfigLoad parse_service_config_text(const std::string& yaml_text,
                                            const ServiceConfig& defaults = {});
ServiceConfigLoad load_service_config_file(const std::string& path,
                                           const ServiceConfig& defaults = {});

// worker_threads with 0 resolved to the number of cores (at least 1).
int effective_worker_threads(const ServiceConfig& config);

// Whether the service talks UDPv4 only: udp_only, or resume. Fast DDS 2.9 cannot reuse a
// killed process's shared-memory port: a service restarted on the agents' host after a crash
// got the dead one's port, the agents kept writing to the old segment, and the new service
// never heard them (docs/dds.md, "When the service restarts").
bool effective_udp_only(const ServiceConfig& config);

// The effective service section as YAML, every key written, for the start-up log.
std::string service_config_to_yaml(const ServiceConfig& config);

// Everything skylink-netsvc runs with.
struct NetsvcConfig {
  Scenario scenario;  // the network, link and power models; missions come from registrations
  ServiceConfig service;
};

// The altitudes the service builds radio maps for at configure and accepts registrations at:
// service.altitudes_m, or the scenario's uav.altitude_m when that is empty. Empty when
// radio_map.enabled is false (the exact model serves every altitude, no map is built).
std::vector<double> radio_map_altitudes_m(const NetsvcConfig& config);

}  // namespace skylink::netsvc
