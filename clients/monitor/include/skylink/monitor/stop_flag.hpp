// The monitor's stop request: set once by the signal thread, waited on by the commands'
// loops, so that SIGINT ends `top` or `hz` at once rather than at the next refresh.
#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>

namespace skylink::monitor {

class StopFlag {
 public:
  void stop(int signal) {
    {
      const std::lock_guard lock(mutex_);
      if (signal_ == 0) signal_ = signal;
    }
    cv_.notify_all();
  }
  // True if stopped, now or within `timeout`.
  template <class Rep, class Period>
  bool wait_for(std::chrono::duration<Rep, Period> timeout) {
    std::unique_lock lock(mutex_);
    return cv_.wait_for(lock, timeout, [this] { return signal_ != 0; });
  }
  template <class Predicate>
  bool wait_for_or(std::chrono::steady_clock::duration timeout, Predicate ready) {
    std::unique_lock lock(mutex_);
    cv_.wait_for(lock, timeout, [&] { return signal_ != 0 || ready(); });
    return signal_ != 0;
  }
  void notify() { cv_.notify_all(); }  // ready() of a waiter may have changed
  int signal() const {
    const std::lock_guard lock(mutex_);
    return signal_;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  int signal_ = 0;
};

}  // namespace skylink::monitor
