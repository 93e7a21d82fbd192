// The service's event counters (lock-free) and a change notifier, so that tests and the
// summary can wait for a count without polling.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>

#include "skylink/netsvc/service_stats.hpp"

namespace skylink::netsvc {

struct Counters {
  using Counter = std::atomic<std::uint64_t>;
  Counter registrations_received{0};
  Counter registrations_accepted{0};
  Counter registrations_answered_again{0};
  std::array<Counter, kReasonCodes> rejections{};
  Counter commands_received{0};
  Counter commands_accepted{0};
  std::array<Counter, kDropReasons> commands_dropped{};
  Counter kpis_published{0};
  Counter commands_replayed{0};
  Counter kpis_superseded{0};
  Counter command_batches_received{0};
  Counter kpi_batches_published{0};
  Counter answers_withheld{0};

  static void bump(Counter& counter) { counter.fetch_add(1, std::memory_order_relaxed); }
  void fill(ServiceStats& stats) const;
};

// A generation counter with a condition variable: notify() after any change; wait_change()
// returns when the generation moved past the one seen, or at the deadline.
class ChangeNotifier {
 public:
  using Clock = std::chrono::steady_clock;

  void notify();
  std::uint64_t generation() const;
  // False at the deadline.
  bool wait_change(std::uint64_t seen, Clock::time_point deadline) const;

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable cv_;
  std::uint64_t generation_ = 0;
};

}  // namespace skylink::netsvc
