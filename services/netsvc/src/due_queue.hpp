// A thread that hands items to a handler at their due time, earliest first (FIFO among equal
// times). The realtime clock's KPIs go out through one of their own, so that a burst of them
// never delays the timer thread's expiry and summary, nor the other way round. Items are
// moved, never copied.
#pragma once

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "skylink/netsvc/loggers.hpp"

namespace skylink::netsvc {

template <class Item>
class DueQueue {
 public:
  using Clock = std::chrono::steady_clock;
  using Handler = std::function<void(Item&)>;

  DueQueue() = default;
  ~DueQueue() { stop(); }
  DueQueue(const DueQueue&) = delete;
  DueQueue& operator=(const DueQueue&) = delete;

  // Starts the thread; a handler that throws is logged on `log_name` and the item dropped.
  void start(Handler handler, std::string log_name) {
    stop();
    const std::lock_guard lock(mutex_);
    handler_ = std::move(handler);
    log_name_ = std::move(log_name);
    running_ = true;
    flushing_ = false;
    stopping_ = false;
    thread_ = std::thread([this] { run(); });
  }

  // Queues `item` for `due`. False when not running or flushing: `item` is left to the caller,
  // who hands it on itself.
  bool push(Clock::time_point due, Item& item) {
    {
      const std::lock_guard lock(mutex_);
      if (!running_ || flushing_) return false;
      heap_.push_back({due, next_order_++, std::move(item)});
      std::push_heap(heap_.begin(), heap_.end(), later);
    }
    cv_.notify_all();
    return true;
  }

  // From now on push() refuses; what is queued is handed on now, in the caller's thread, in
  // due order.
  void flush() {
    std::vector<Item> pending;
    {
      const std::lock_guard lock(mutex_);
      flushing_ = true;
      while (!heap_.empty()) pending.push_back(pop());
    }
    for (Item& item : pending) handle(item);
  }

  // Flushes, then joins. Idempotent.
  void stop() {
    flush();
    {
      const std::lock_guard lock(mutex_);
      stopping_ = true;
      running_ = false;
    }
    cv_.notify_all();
    if (thread_.joinable()) thread_.join();
  }

 private:
  struct Slot {
    Clock::time_point due;
    std::uint64_t order = 0;
    Item item;
  };
  static bool later(const Slot& a, const Slot& b) {
    return a.due != b.due ? a.due > b.due : a.order > b.order;
  }

  Item pop() {
    std::pop_heap(heap_.begin(), heap_.end(), later);
    Item item = std::move(heap_.back().item);
    heap_.pop_back();
    return item;
  }

  void handle(Item& item) const {
    try {
      handler_(item);
    } catch (const std::exception& e) {
      logger(log_name_)->error("due task failed: {}", e.what());
    } catch (...) {
      logger(log_name_)->error("due task failed with an unknown exception");
    }
  }

  void run() {
    std::vector<Item> due;
    std::unique_lock lock(mutex_);
    while (!stopping_) {
      if (heap_.empty()) {
        cv_.wait(lock);
      } else {
        cv_.wait_until(lock, heap_.front().due);
      }
      if (stopping_) break;
      const Clock::time_point now = Clock::now();
      while (!heap_.empty() && heap_.front().due <= now) due.push_back(pop());
      if (due.empty()) continue;
      lock.unlock();
      for (Item& item : due) handle(item);
      due.clear();
      lock.lock();
    }
  }

  Handler handler_;
  std::string log_name_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<Slot> heap_;
  std::uint64_t next_order_ = 0;
  bool running_ = false;
  bool flushing_ = false;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace skylink::netsvc
