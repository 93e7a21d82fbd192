#include "worker_pool.hpp"

#include <exception>

#include "skylink/netsvc/loggers.hpp"

namespace skylink::netsvc {

void WorkerPool::start(int threads, std::string log_name) {
  stop();
  log_name_ = std::move(log_name);
  {
    const std::lock_guard lock(mutex_);
    stopping_ = false;
  }
  threads_.reserve(static_cast<std::size_t>(threads));
  for (int i = 0; i < threads; ++i) threads_.emplace_back([this] { run(); });
}

bool WorkerPool::post(Task task) {
  {
    const std::lock_guard lock(mutex_);
    if (stopping_ || threads_.empty()) return false;
    tasks_.push_back(std::move(task));
  }
  cv_.notify_one();
  return true;
}

void WorkerPool::stop() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  cv_.notify_all();
  for (std::thread& thread : threads_) thread.join();
  threads_.clear();
}

std::size_t WorkerPool::queued() const {
  const std::lock_guard lock(mutex_);
  return tasks_.size();
}

void WorkerPool::run() {
  SamplerCache samplers;
  for (;;) {
    Task task;
    {
      std::unique_lock lock(mutex_);
      cv_.wait(lock, [this] { return stopping_ || !tasks_.empty(); });
      if (tasks_.empty()) return;  // stopping, and everything queued has run
      task = std::move(tasks_.front());
      tasks_.pop_front();
    }
    try {
      task(samplers);
    } catch (const std::exception& e) {
      logger(log_name_)->error("task failed: {}", e.what());
    } catch (...) {
      logger(log_name_)->error("task failed with an unknown exception");
    }
  }
}

}  // namespace skylink::netsvc
