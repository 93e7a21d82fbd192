// skylink-stress's options: the fleet (UAVs, processes, faulty share), the clock, the bounds,
// and where the service and the outputs are. A coordinator process starts --shards
// skylink-netsvc processes and the agent processes (this program again, with --worker); both
// read these options.
#pragma once

#include <cstdint>
#include <string>

#include "skylink/common/field_error.hpp"
#include "skylink/dds/security.hpp"

namespace skylink::stress {

struct StressOptions {
  std::uint32_t uavs = 1000;        // UAVs in all
  std::uint32_t procs = 4;          // agent processes for the healthy UAVs (one participant each)
  double faulty_pct = 0.0;          // share of UAVs, in %, flown by a faulty agent process
  std::string clock = "lockstep";   // lockstep | realtime
  double time_scale = 1.0;          // realtime: wall seconds per simulated second
  double ramp_s = 2.0;              // registrations spread over this long
  double duration_s = 300.0;        // the run stops after this long whatever happens
  std::uint32_t max_segments = 50;  // segments per mission (50 m each)
  std::string out = "out/stress";
  bool plot = false;
  std::string config;        // scenario YAML; "" = the embedded paper scenario
  std::string service_bin;   // skylink-netsvc; "" = next to this program or in the build tree
  std::string qos_file;      // Fast DDS profiles for the service and the agents; "" = embedded
  std::uint32_t domain = 0;  // 0 = derived from the process id
  std::uint32_t service_workers = 0;  // --workers of the service; 0 = its default
  double command_deadline_s = 10.0;   // the service's (its default); faulty UAVs expire after it
  std::uint32_t first_uav_id = 1;
  std::uint32_t shards = 1;  // skylink-netsvc processes, each serving a contiguous id range
  bool udp_only = false;     // UDPv4 only, no shared memory: the service(s) and the agents
  // How the healthy agent processes take their KPIs and send their commands: per-uav (the
  // keyed per-UAV topics) or batch (one sample per process and round, docs/dds.md).
  std::string delivery = "per-uav";
  // DDS Security: a scripts/make-pki.sh folder; the service(s) use its identity netsvc, the
  // agent processes its identity stress. "" = security off.
  std::string security_dir;
  // Internal: set by the coordinator for an agent process.
  int worker_index = -1;  // 0..procs-1 healthy, procs = the faulty process
};

// The identities of --security-dir that the service(s) and the agent processes use.
inline constexpr const char* kStressServiceIdentity = "netsvc";
inline constexpr const char* kStressAgentIdentity = "stress";

// The agent processes' DDS Security: off, or identity stress of --security-dir.
dds::SecurityConfig stress_agent_security(const StressOptions& o);

inline constexpr std::uint32_t kMaxUavs = 100'000;
inline constexpr std::uint32_t kMaxProcs = 64;
inline constexpr std::uint32_t kMaxSegments = 10'000;
inline constexpr std::uint32_t kMaxShards = 8;

// Every option against its range, all errors at once.
FieldErrors validate_stress_options(const StressOptions& options);

// How the UAVs are split: healthy ids first, split evenly over procs; the faulty ones last.
struct FleetSplit {
  std::uint32_t healthy = 0;
  std::uint32_t faulty = 0;
  // First and last id of agent process `index` (0..procs-1 healthy, procs = faulty); an empty
  // range has first > last.
  std::uint32_t first(const StressOptions& o, int index) const;
  std::uint32_t last(const StressOptions& o, int index) const;
};
FleetSplit split_fleet(const StressOptions& options);

// A contiguous, inclusive range of uav_ids.
struct UavRange {
  std::uint32_t first = 0;
  std::uint32_t last = 0;
  std::uint32_t size() const { return last - first + 1; }
};
// The ids shard `index` (0..shards-1) serves: [first_uav_id, first_uav_id + uavs - 1] cut into
// `shards` contiguous ranges, in order, whose sizes differ by at most one (the same
// floor(i * uavs / shards) boundaries as split_fleet's processes). Needs 1 <= shards <= uavs.
UavRange shard_range(const StressOptions& options, std::uint32_t index);

}  // namespace skylink::stress
