// skylink_dds_ceiling: how many lock-step segments per second Fast DDS itself carries with
// Skylink's topics, types, QoS profiles and endpoints, and nothing else (no registration, no
// model, no learning), so that skylink-stress's throughput can be read as a share of it
// (scripts/ceiling-vs-stress.sh runs both, in turns).
//
// One service process and --procs agent processes, started by this one (the coordinator) as
// skylink-stress starts skylink-netsvc and its agents: agent i flies a contiguous share of the
// uav_ids 1..--uavs. Every agent writes the SpeedCommand of segment 0 of all its UAVs at once,
// once every process has matched; the service answers each command with that segment's
// LinkKpi; the agent answers each KPI with the next command, for --segments segments.
//   skylink_dds_ceiling --uavs 1000 --procs 4 --segments 20
//   skylink_dds_ceiling --uavs 100 --procs 2 --service-thread --json out/ceiling.json
// Exit: 0 every KPI once and in order, 1 one lost, repeated or reordered (named), 2 a bad
// option (named, with its range), 3 the run could not be made.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <map>
#include <string>

#include "dds_ceiling_agent.hpp"
#include "dds_ceiling_coordinator.hpp"
#include "dds_ceiling_options.hpp"
#include "dds_ceiling_service.hpp"

namespace {

using skylink::ceiling::CeilingOptions;
using skylink::ceiling::Role;

void add_options(CLI::App& app, CeilingOptions& o) {
  app.add_option("--uavs", o.uavs, "UAVs in all")->capture_default_str();
  app.add_option("--procs", o.procs, "Agent processes (one DDS participant each)")
      ->capture_default_str();
  app.add_option("--segments", o.segments, "Lock-step segments per UAV")->capture_default_str();
  app.add_flag("--udp-only", o.udp_only,
               "UDPv4 only, no shared memory, for the service and the agents (default: both), "
               "as skylink-stress --udp-only");
  app.add_flag("--service-thread", o.service_thread,
               "The service writes each KPI from one worker thread fed by a queue, as "
               "skylink-netsvc does (default: from the command listener, no hand-off)");
  app.add_option("--domain", o.domain, "DDS domain (default: derived from the process id)");
  app.add_option("--json", o.json, "Write the result as JSON to this file");
  app.add_option("--timeout-s", o.timeout_s,
                 "Longest wait for discovery, and for the run after the start, s")
      ->capture_default_str();
  const std::map<std::string, Role> roles{{"service", Role::service}, {"agent", Role::agent}};
  app.add_option("--role", o.role, "(internal) service or agent")
      ->transform(CLI::CheckedTransformer(roles))
      ->group("");
  app.add_option("--index", o.index, "(internal) agent process index")->group("");
  app.add_option("--run-dir", o.run_dir, "(internal) the coordinator's run folder")->group("");
  app.add_option("--partition", o.partition, "(internal) the run's DDS partition")->group("");
}

}  // namespace

int main(int argc, char** argv) {
  namespace sc = skylink::ceiling;
  CLI::App app{"skylink_dds_ceiling: Fast DDS's lock-step ceiling with Skylink's topics and QoS"};
  CeilingOptions options;
  add_options(app, options);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? sc::kExitPass : sc::kExitBadInput;
  }
  const skylink::FieldErrors errors = sc::validate_ceiling_options(options);
  if (!errors.empty()) {
    std::fprintf(stderr, "skylink_dds_ceiling: %zu bad option(s):\n", errors.size());
    for (const auto& e : errors) std::fprintf(stderr, "  %s\n", e.to_string().c_str());
    return sc::kExitBadInput;
  }
  const char* who = "coordinator";
  try {
    switch (options.role) {
      case Role::coordinator:
        return sc::run_coordinator(options);
      case Role::service:
        who = "service";
        return sc::run_service(options);
      case Role::agent:
        who = "agents";
        return sc::run_agent(options);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skylink_dds_ceiling %s: %s\n", who, e.what());
  }
  return sc::kExitCannotRun;
}
