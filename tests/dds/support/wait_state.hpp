// A mutex, a condition variable and a bounded wait: what the test endpoints' listeners use to
// hand events to the test thread. No sleeps: every wait ends when its condition holds or the
// timeout expires.
#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>

namespace skylink::dds::testing {

// Generous bounds: they only matter when something is broken, and CI machines are slow.
inline constexpr std::chrono::seconds kDiscoveryTimeout{30};
inline constexpr std::chrono::seconds kDataTimeout{60};

class WaitState {
 public:
  // Runs `change` under the lock, then wakes every waiter.
  template <class Change>
  void update(Change&& change) {
    {
      const std::lock_guard lock(mutex_);
      change();
    }
    cv_.notify_all();
  }

  // Waits until predicate() holds (checked under the lock); false on timeout.
  template <class Predicate>
  bool wait_for(std::chrono::milliseconds timeout, Predicate&& predicate) {
    std::unique_lock lock(mutex_);
    return cv_.wait_for(lock, timeout, predicate);
  }

  // Runs `read` under the lock and returns its result.
  template <class Read>
  auto locked(Read&& read) {
    const std::lock_guard lock(mutex_);
    return read();
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
};

}  // namespace skylink::dds::testing
