// One thread for what happens at a time rather than on an event: the releases of KPIs held
// for an agent whose reader matched (one-shot tasks, run at once off the DDS thread), the pop
// of what is due in the fleet (expiry, disposal) and the periodic summary (periodic tasks).
// Tasks run one at a time on the timer thread and must be short. (The realtime clock's KPIs
// have a thread of their own: due_queue.hpp.)
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <queue>
#include <string>
#include <thread>
#include <vector>

namespace skylink::netsvc {

class TimerThread {
 public:
  using Clock = std::chrono::steady_clock;
  using Task = std::function<void()>;

  TimerThread() = default;
  ~TimerThread() { stop(); }
  TimerThread(const TimerThread&) = delete;
  TimerThread& operator=(const TimerThread&) = delete;

  // Runs `task` every `period`, first at start() + period. Only before start().
  void every(Clock::duration period, Task task);
  void start(std::string log_name);

  // Runs `task` at `due`. False when the timer is not running or is flushing: the task is
  // not kept and the caller runs it itself.
  bool schedule(Clock::time_point due, Task task);

  // From now on schedule() refuses; the pending one-shot tasks run now, in the caller's
  // thread, in due order. Periodic tasks go on until stop().
  void flush();

  // Flushes, then joins. Periodic tasks are forgotten. Idempotent.
  void stop();

 private:
  struct OneShot {
    Clock::time_point due;
    std::uint64_t order = 0;  // FIFO among equal due times
    Task task;
    bool operator>(const OneShot& other) const {
      return due != other.due ? due > other.due : order > other.order;
    }
  };
  struct Periodic {
    Clock::duration period;
    Clock::time_point next;
    Task task;
  };

  void run();
  void run_task(const Task& task) const;

  std::string log_name_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::priority_queue<OneShot, std::vector<OneShot>, std::greater<>> one_shots_;
  std::vector<Periodic> periodic_;
  std::uint64_t next_order_ = 0;
  bool running_ = false;
  bool flushing_ = false;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace skylink::netsvc
