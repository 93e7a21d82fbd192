// Rate limiting for rejection log lines: per reason at most `burst` lines per window; the
// rest are counted and reported in one line when the next window opens. The counts of every
// rejection are kept apart (ServiceStats) and printed in the periodic summary.
#pragma once

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <mutex>

namespace skylink::netsvc {

template <std::size_t Reasons>
class RateLimitedLog {
 public:
  using Clock = std::chrono::steady_clock;

  struct Decision {
    bool log = false;              // write this rejection's line
    std::uint64_t suppressed = 0;  // lines held back in the window that just closed
  };

  RateLimitedLog(std::uint32_t burst, Clock::duration window) : burst_(burst), window_(window) {}

  // The lines held back so far, per reason; the windows start afresh.
  std::array<std::uint64_t, Reasons> drain(Clock::time_point now) {
    const std::lock_guard lock(mutex_);
    std::array<std::uint64_t, Reasons> out{};
    for (std::size_t r = 0; r < Reasons; ++r) {
      out[r] = slots_[r].suppressed;
      slots_[r] = Slot{now, 0, 0};
    }
    return out;
  }

  Decision check(std::size_t reason, Clock::time_point now) {
    const std::lock_guard lock(mutex_);
    Slot& slot = slots_[reason];
    Decision decision;
    if (now - slot.window_start >= window_) {
      decision.suppressed = slot.suppressed;
      slot = Slot{now, 0, 0};
    }
    if (slot.logged < burst_) {
      ++slot.logged;
      decision.log = true;
    } else {
      ++slot.suppressed;
    }
    return decision;
  }

 private:
  struct Slot {
    Clock::time_point window_start{};
    std::uint32_t logged = 0;
    std::uint64_t suppressed = 0;
  };

  std::uint32_t burst_;
  Clock::duration window_;
  std::mutex mutex_;
  std::array<Slot, Reasons> slots_{};
};

}  // namespace skylink::netsvc
