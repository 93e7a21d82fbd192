#include "timer_thread.hpp"

#include <algorithm>
#include <exception>

#include "skylink/netsvc/loggers.hpp"

namespace skylink::netsvc {

void TimerThread::every(Clock::duration period, Task task) {
  const std::lock_guard lock(mutex_);
  periodic_.push_back({period, Clock::time_point{}, std::move(task)});
}

void TimerThread::start(std::string log_name) {
  log_name_ = std::move(log_name);
  const std::lock_guard lock(mutex_);
  const Clock::time_point now = Clock::now();
  for (Periodic& p : periodic_) p.next = now + p.period;
  running_ = true;
  flushing_ = false;
  stopping_ = false;
  thread_ = std::thread([this] { run(); });
}

bool TimerThread::schedule(Clock::time_point due, Task task) {
  {
    const std::lock_guard lock(mutex_);
    if (!running_ || flushing_) return false;
    one_shots_.push({due, next_order_++, std::move(task)});
  }
  cv_.notify_all();
  return true;
}

void TimerThread::flush() {
  std::vector<Task> pending;
  {
    const std::lock_guard lock(mutex_);
    flushing_ = true;
    while (!one_shots_.empty()) {
      pending.push_back(one_shots_.top().task);
      one_shots_.pop();
    }
  }
  for (const Task& task : pending) run_task(task);
}

void TimerThread::stop() {
  flush();
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
    running_ = false;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
  const std::lock_guard lock(mutex_);
  periodic_.clear();
}

void TimerThread::run_task(const Task& task) const {
  try {
    task();
  } catch (const std::exception& e) {
    logger(log_name_)->error("timer task failed: {}", e.what());
  } catch (...) {
    logger(log_name_)->error("timer task failed with an unknown exception");
  }
}

void TimerThread::run() {
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    Clock::time_point next = Clock::time_point::max();
    if (!one_shots_.empty()) next = one_shots_.top().due;
    for (const Periodic& p : periodic_) next = std::min(next, p.next);
    if (next == Clock::time_point::max()) {
      cv_.wait(lock);
    } else {
      cv_.wait_until(lock, next);
    }
    if (stopping_) break;
    const Clock::time_point now = Clock::now();
    std::vector<Task> due;
    while (!one_shots_.empty() && one_shots_.top().due <= now) {
      due.push_back(one_shots_.top().task);
      one_shots_.pop();
    }
    for (Periodic& p : periodic_) {
      if (p.next <= now) {
        due.push_back(p.task);
        // Skip missed periods rather than running a burst of them.
        while (p.next <= now) p.next += p.period;
      }
    }
    lock.unlock();
    for (const Task& task : due) run_task(task);
    lock.lock();
  }
}

}  // namespace skylink::netsvc
