// A fixed pool of threads taking tasks from one FIFO queue. Each thread owns a SamplerCache
// (link samplers are not thread-safe), handed to every task it runs. The service keeps at
// most one task per UAV queued or running, so a UAV's segments never run two at once and
// one UAV's slow segment never holds up another UAV's.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "sampler_cache.hpp"

namespace skylink::netsvc {

class WorkerPool {
 public:
  using Task = std::function<void(SamplerCache&)>;

  WorkerPool() = default;
  ~WorkerPool() { stop(); }
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  // Starts `threads` threads. A task that throws is logged on `log_name` and dropped.
  void start(int threads, std::string log_name);
  // Queues a task; false once stop() has begun (the task is dropped).
  bool post(Task task);
  // Runs what is queued, then joins the threads. Idempotent.
  void stop();

  std::size_t queued() const;
  int threads() const { return static_cast<int>(threads_.size()); }

 private:
  void run();

  std::string log_name_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Task> tasks_;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace skylink::netsvc
