// skylink_dds_ceiling's options, their ranges, and how the UAVs are split over the agent
// processes. One program plays three roles: the coordinator (what the user starts), the service
// and the agents (started by the coordinator with --role).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "skylink/common/field_error.hpp"

namespace skylink::ceiling {

inline constexpr std::uint32_t kMaxUavs = 100'000;
inline constexpr std::uint32_t kMaxProcs = 64;
inline constexpr std::uint32_t kMaxSegments = 100'000;
inline constexpr double kMaxTimeout_s = 86'400.0;

// Exit codes, as skylink-stress's.
inline constexpr int kExitPass = 0;
inline constexpr int kExitLost = 1;      // a KPI lost, duplicated or out of order
inline constexpr int kExitBadInput = 2;  // an option out of its range
inline constexpr int kExitCannotRun = 3;

enum class Role { coordinator, service, agent };

struct CeilingOptions {
  std::uint32_t uavs = 1000;    // UAVs in all
  std::uint32_t procs = 4;      // agent processes (one participant each)
  std::uint32_t segments = 20;  // lock-step segments per UAV
  bool udp_only = false;        // UDPv4 only, no shared memory, for every process
  // The service answers each command on one worker thread of its own, through a queue, as
  // skylink-netsvc does; default: from the command reader's listener (no hand-off).
  bool service_thread = false;
  std::uint32_t domain = 0;  // 0 = derived from the coordinator's pid
  std::string json;          // result file; "" = none
  double timeout_s = 120.0;  // for discovery, and for the run after the start
  // Internal: set by the coordinator for its children.
  Role role = Role::coordinator;
  int index = -1;         // agent process 0..procs-1
  std::string run_dir;    // where the children leave their ready marks and results
  std::string partition;  // DDS partition of this run, apart from any other on the domain
};

// Every option against its range, all errors at once.
FieldErrors validate_ceiling_options(const CeilingOptions& options);

// The uav_ids of agent process `index`: a contiguous range, split as skylink-stress splits its
// healthy UAVs (floor(i * uavs / procs) boundaries, from uav_id 1), so that each agent's
// uav_id filter is the single range "first-last", as skylink-agent's is in a stress run.
struct UavSpan {
  std::uint32_t first = 0;
  std::uint32_t last = 0;  // inclusive
  std::uint32_t size() const { return last - first + 1; }
};
UavSpan agent_span(const CeilingOptions& options, int index);

// The command line of a child: this program again with the role and the run's options.
std::vector<std::string> child_argv(const CeilingOptions& options, const std::string& self,
                                    Role role, int index);

const char* mode_name(const CeilingOptions& options);  // "listener" or "thread"

}  // namespace skylink::ceiling
