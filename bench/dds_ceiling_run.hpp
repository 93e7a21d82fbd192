// What the three roles of skylink_dds_ceiling share: the participant of a child, the files a
// child leaves in the run folder (a ready mark once its endpoints matched, its result), the
// signals the coordinator drives the children with, CPU time, and a counter with a bounded wait.
//
// The coordinator sends SIGUSR1 to the agents when every process has matched (start), and
// SIGTERM to the service when every agent has ended (stop). Both are blocked in every thread of
// a child (block_signals before the participant exists) and taken with sigtimedwait.
#pragma once

#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdint>
#include <initializer_list>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>

#include "dds_ceiling_options.hpp"
#include "skylink/dds/participant.hpp"

namespace skylink::ceiling {

using Clock = std::chrono::steady_clock;

inline constexpr int kStartSignal = SIGUSR1;
inline constexpr int kStopSignal = SIGTERM;

// The embedded QoS profiles, the run's domain and partition, --udp-only as skylink-stress
// passes it to skylink-netsvc and skylink-agent (QosOverrides::udp_only).
dds::ParticipantConfig child_participant(const CeilingOptions& options, std::string name);

// User + system CPU of this process, all threads.
double process_cpu_s();

// Steady clock as nanoseconds: one clock for every process of the host (CLOCK_MONOTONIC).
std::int64_t steady_ns(Clock::time_point t);

// Blocks the signals in the calling thread; threads created after inherit the mask.
void block_signals(std::initializer_list<int> signals);
// Waits up to `limit` for one of the (blocked) signals: the signal, or 0 on timeout.
int wait_signal(std::initializer_list<int> signals, std::chrono::duration<double> limit);

// "<run_dir>/<name>.ready" and "<run_dir>/<name>.json"; name "service" or "agents-<i>".
std::string ready_path(const std::string& run_dir, const std::string& name);
std::string result_path(const std::string& run_dir, const std::string& name);
std::string child_name(Role role, int index);
// Written to a temporary name and renamed, so a reader never sees half a file. Throws.
void write_file_atomically(const std::string& path, const std::string& text);
// Throws std::runtime_error naming the file.
nlohmann::json read_json_file(const std::string& path);

// A count that DDS listeners change and a main thread waits on.
class Gate {
 public:
  void add(std::int64_t n);
  std::int64_t count() const;
  // True once count() >= n; false after `limit`.
  bool wait_at_least(std::int64_t n, std::chrono::duration<double> limit);

 private:
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::int64_t count_ = 0;
};

}  // namespace skylink::ceiling
