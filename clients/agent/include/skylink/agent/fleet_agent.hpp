// The DDS host of one agent process: one participant, one content-filtered reader on
// link_kpi and one on registration_status for all of the process's UAVs (option B of
// docs/dds.md), dispatching each sample by uav_id to that UAV's UavAgent, one registration
// writer and one speed-command writer. Commands are queued from the KPI listener for one
// sender thread (command_outbox.hpp).
//
// Batched delivery (FleetConfig::batch_id != 0, docs/dds.md "Batched delivery"): every UAV
// registers with the batch_id; the KPIs come as LinkKpiBatch samples on a reader filtered on
// the batch_id (a batch of another participant is ignored, counted), each KPI goes to its
// UAV's learner exactly as a per-UAV one, and the commands ready in one take leave as one
// SpeedCommandBatch (several past MAX_BATCH_UAVS).
//
//   FleetAgent fleet(profile, config);  // entities created, nothing written
//   fleet.start();                      // every UAV's Registration
//   FleetOutcome outcome = fleet.run(progress);  // until all are done/failed, or stop()
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "skylink/agent/agent_profile.hpp"
#include "skylink/agent/uav_agent.hpp"
#include "skylink/dds/participant.hpp"
#include "skylink/kpi.h"

namespace skylink::agent {

struct FleetConfig {
  std::vector<std::uint32_t> uav_ids;  // ascending, non-empty (parse_uav_ids)
  std::uint64_t seed_base = 1;         // rd_seed_for(uav, uav_ids.front(), seed_base)
  dds::ParticipantConfig participant;
  // A UAV that hears nothing from the service for this long (no status after its
  // registration, no KPI after a command) is given up: FailureKind::timed_out.
  double timeout_s = 60.0;
  // Once a service is present, start() waits at most this long for the hello of every service
  // present (status.idl) before it registers: written earlier, a registration can reach a
  // service after a copy a stranger made of it (docs/dds.md, "Threat model"). A service
  // that says no hello (an older one) costs this much once, and a warning.
  double hello_timeout_s = 5.0;
  // start() spreads the registrations evenly over this many seconds (0 = all at once).
  double registration_ramp_s = 0.0;
  // 0: the per-UAV topics. Else batched delivery under this id (Registration::batch_id).
  std::uint32_t batch_id = 0;
  // Called from the KPI listener for each KPI that answers a command of this process, with
  // the time from just before the command's write to the KPI's take (the agent's view of a
  // lock-step loop: transport both ways plus the service's queue and computation) and the
  // KPI itself. Must be cheap and thread-safe; empty = not measured.
  std::function<void(const msg::LinkKpi& kpi, std::chrono::steady_clock::duration loop)> on_loop;
};

struct FleetProgress {
  std::size_t uavs = 0, waiting = 0, registered = 0, flying = 0, done = 0, failed = 0;
  std::size_t segments_done = 0;     // KPIs taken by the learners, all UAVs
  std::size_t segments_planned = 0;  // uavs * segments
};

// Sample counts of the readers, for tests and logs.
struct FleetCounters {
  std::uint64_t kpi_samples = 0;     // valid LinkKpi samples delivered to the reader
  std::uint64_t kpi_foreign = 0;     // ... for a uav_id this process does not host
  std::uint64_t kpi_ignored = 0;     // duplicates and KPIs of another flight
  std::uint64_t status_samples = 0;  // valid RegistrationStatus samples (not the hellos)
  std::uint64_t hellos = 0;          // services' hellos to our registration writer (status.idl)
  std::uint64_t status_foreign = 0;
  std::uint64_t status_stale = 0;       // written before this process registered the UAV
  std::uint64_t commands = 0;           // SpeedCommands written
  std::uint64_t commands_deferred = 0;  // first commands held until the service's reader matched
  // Samples for a hosted UAV that the agent does not act on (docs/dds.md, "Threat model"):
  std::uint64_t status_not_ours = 0;  // answers to another writer's registration of the uav_id
  std::uint64_t status_impostor = 0;  // statuses of a flight from other than its service
  std::uint64_t kpi_impostor = 0;     // KPIs from other than the service that accepted the UAV
  std::uint64_t restarts_held = 0;    // acceptances from a second service, held while the first
                                      // one's status writer is still matched
  std::uint64_t resumes = 0;          // flights a new service took over (resumed or restarted)
  std::uint64_t kpis_held_for_resume = 0;  // impostor KPIs held in case their participant's
                                           // acceptance is taken (a restarted service)
  // Batched delivery (kpi_samples above counts the KPIs in the batches):
  std::uint64_t kpi_batches = 0;          // valid LinkKpiBatch samples of this process's batch
  std::uint64_t kpi_batches_foreign = 0;  // ... of another participant's batch of the same id
  std::uint64_t command_batches = 0;      // SpeedCommandBatch samples written
};

struct UavResult {
  std::uint32_t uav_id = 0;
  std::uint64_t rd_seed = 0;
  UavState state = UavState::waiting;
  Failure failure;
  MissionRun run;
  std::size_t segments_planned = 0;
  double flight_wall_s = 0.0;
  bool accepted = false;  // the service accepted the registration at least once
  // The longest wait for a KPI (since the previous one, or the acceptance) and the segment
  // whose KPI ended it; the number of new services that took the flight over.
  double longest_kpi_gap_s = 0.0;
  std::uint32_t longest_gap_segment = 0;
  std::uint32_t resumes = 0;
};

struct FleetOutcome {
  bool interrupted = false;
  int signal = 0;                                      // the signal given to stop(), 0 if none
  std::vector<std::uint32_t> done, failed, timed_out;  // timed_out is a subset of failed
};

class FleetAgent {
 public:
  // Creates the participant and its entities; throws std::runtime_error on a DDS failure and
  // InputError if a UAV's registration cannot be represented. `profile` must outlive this.
  FleetAgent(const AgentProfile& profile, FleetConfig config);
  ~FleetAgent();
  FleetAgent(const FleetAgent&) = delete;
  FleetAgent& operator=(const FleetAgent&) = delete;

  // Waits (at most timeout_s, or until stop()) for a service: a participant whose readers
  // match both our registration and our speed_command writers; then (at most
  // hello_timeout_s) for every such service's hello. Then writes every UAV's Registration
  // (protocol step 1), over registration_ramp_s. Once.
  void start();

  // Blocks until every UAV is done or failed, or stop() is called (the unfinished UAVs then
  // end as interrupted). Checks the timeout and calls progress every progress_period.
  FleetOutcome run(const std::function<void(const FleetProgress&)>& progress = {},
                   std::chrono::milliseconds progress_period = std::chrono::milliseconds(250));

  // Thread-safe; wakes run(). `signal` is reported in FleetOutcome.
  void stop(int signal = 0);

  FleetProgress progress() const;
  FleetCounters counters() const;
  std::vector<UavResult> results() const;  // in uav_id order
  const FleetConfig& config() const;
  dds::Participant& participant();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace skylink::agent
