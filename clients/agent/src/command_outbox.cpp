#include "command_outbox.hpp"

#include <utility>

namespace skylink::agent {

CommandOutbox::CommandOutbox(Send send) : send_(std::move(send)), sender_([this] { run(); }) {}

void CommandOutbox::post(msg::SpeedCommand command) {
  {
    const std::lock_guard lock(mutex_);
    if (stopping_) return;
    queue_.push_back(std::move(command));
  }
  cv_.notify_one();
}

void CommandOutbox::post_all(std::vector<msg::SpeedCommand> commands) {
  if (commands.empty()) return;
  {
    const std::lock_guard lock(mutex_);
    if (stopping_) return;
    if (queue_.empty()) {
      queue_.swap(commands);
    } else {
      queue_.insert(queue_.end(), commands.begin(), commands.end());
    }
  }
  cv_.notify_one();
}

void CommandOutbox::stop() {
  {
    const std::lock_guard lock(mutex_);
    if (stopping_ && !sender_.joinable()) return;
    stopping_ = true;
  }
  cv_.notify_one();
  if (sender_.joinable()) sender_.join();
}

void CommandOutbox::run() {
  std::vector<msg::SpeedCommand> batch;
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      cv_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (queue_.empty()) return;  // stopping, and everything queued is written
      batch.swap(queue_);
    }
    // Outside the lock: the listeners keep queueing while this batch goes out.
    send_(batch);
    batch.clear();
  }
}

}  // namespace skylink::agent
