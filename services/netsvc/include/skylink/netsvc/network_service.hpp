// skylink-netsvc as a library: one DDS participant, the fleet store, a worker pool that
// flies segments with core, and the timers (expiry, realtime clock, summary). An explicit
// lifecycle, so start-up and teardown are testable states:
//
//   unconfigured --configure()--> inactive --activate()--> active
//        active --deactivate()--> inactive --shutdown()--> finalized
//
//   configure   checks the configuration, builds the scenario's world, creates the
//               participant and the three writers (registration_status, link_kpi,
//               link_kpi_batch)
//   activate    starts the threads and creates the three readers (registration,
//               speed_command, speed_command_batch): from now on registrations and commands
//               are served
//   deactivate  stops taking registrations (REASON_SHUTTING_DOWN) and commands, finishes the
//               segments in flight (realtime: publishes their KPIs now), deletes the readers,
//               stops the threads, disposes every instance and waits (bounded) for the agents
//               to acknowledge; the fleet is then empty and activate() may run again
//   shutdown    deactivates if needed, deletes the writers, then the participant
//
// The destructor shuts down. Methods are not meant to be called concurrently with each other
// (one controlling thread); stats(), wait_for() and uav_state() may be called from any thread.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "skylink/dds/writer_identity.hpp"
#include "skylink/netsvc/service_config.hpp"
#include "skylink/netsvc/service_stats.hpp"

namespace skylink::netsvc {

enum class Lifecycle : std::uint8_t { unconfigured, inactive, active, finalized };
const char* lifecycle_name(Lifecycle state);

class NetworkService {
 public:
  explicit NetworkService(NetsvcConfig config);
  ~NetworkService();
  NetworkService(const NetworkService&) = delete;
  NetworkService& operator=(const NetworkService&) = delete;

  // Each throws std::logic_error when called in the wrong state. configure() throws
  // InputError for a bad configuration and std::runtime_error when DDS refuses.
  void configure();
  void activate();
  // The first step of deactivate(), on its own: registrations are answered
  // REASON_SHUTTING_DOWN and commands dropped; segments in flight still finish. Only active.
  void stop_accepting();
  void deactivate();
  void shutdown();

  Lifecycle lifecycle() const;
  const NetsvcConfig& config() const;

  ServiceStats stats() const;
  // Waits until predicate(stats()) holds, re-checking on every change; false on timeout.
  bool wait_for(const std::function<bool(const ServiceStats&)>& predicate,
                std::chrono::milliseconds timeout) const;
  std::optional<UavState> uav_state(std::uint32_t uav_id) const;

  // The summary line over the period since the last periodic summary (format_summary).
  std::string summary_line() const;

  // The port of service.metrics_listen (the one chosen for port 0); 0 without metrics or
  // before configure().
  int metrics_port() const;

  // The participant's GUID (its prefix is in every sample the service writes). Configured only.
  dds::WriterGuid participant_guid() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace skylink::netsvc
