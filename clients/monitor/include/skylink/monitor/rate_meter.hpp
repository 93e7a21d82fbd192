// Rate of a growing counter over a sliding time window: the counter is read at each report
// (`skylink-monitor hz`, `top`), the rate is its growth over the oldest reading still in the
// window. No per-sample timestamps: a fleet's 20,000 KPIs a second cost nothing here.
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>

namespace skylink::monitor {

class RateMeter {
 public:
  using Clock = std::chrono::steady_clock;

  explicit RateMeter(Clock::duration window) : window_(window) {}

  // The counter's value at `now`; readings older than the window (but the newest such one,
  // the window's start) are dropped.
  void add(Clock::time_point now, std::uint64_t count) {
    readings_.push_back({now, count});
    while (readings_.size() > 2 && readings_[1].time <= now - window_) readings_.pop_front();
  }

  // [1/s] growth per second between the oldest and newest readings; 0 before two readings.
  double per_second() const {
    if (readings_.size() < 2) return 0.0;
    const double dt_s =
        std::chrono::duration<double>(readings_.back().time - readings_.front().time).count();
    if (dt_s <= 0.0) return 0.0;
    return static_cast<double>(readings_.back().count - readings_.front().count) / dt_s;
  }

  // [s] the time the rate is taken over.
  double span_s() const {
    if (readings_.size() < 2) return 0.0;
    return std::chrono::duration<double>(readings_.back().time - readings_.front().time).count();
  }

 private:
  struct Reading {
    Clock::time_point time;
    std::uint64_t count = 0;
  };
  Clock::duration window_;
  std::deque<Reading> readings_;
};

}  // namespace skylink::monitor
