// The agent's SpeedCommands leave through one sender thread of their own. The KPI listener
// (a Fast DDS receive thread) only queues a command; the sender takes everything queued and
// writes it. So no DDS write runs inside a listener: a synchronous write there can wait for
// acknowledgements that only that same receive thread would process, and a Fast DDS
// asynchronous writer costs a flow-controller thread that perf showed to take more than half
// of an agent process's CPU at 2,500 UAVs per process.
#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "skylink/command.h"

namespace skylink::agent {

class CommandOutbox {
 public:
  // Writes the commands taken at once (one sample each, or batches of them) and deals with a
  // failed write itself.
  using Send = std::function<void(const std::vector<msg::SpeedCommand>&)>;

  explicit CommandOutbox(Send send);
  ~CommandOutbox() { stop(); }
  CommandOutbox(const CommandOutbox&) = delete;
  CommandOutbox& operator=(const CommandOutbox&) = delete;

  // Queues a command for the sender thread; dropped once stop() has begun.
  void post(msg::SpeedCommand command);
  // Queues several, so that the sender takes them together.
  void post_all(std::vector<msg::SpeedCommand> commands);
  // Writes what is queued, then joins the sender. Idempotent.
  void stop();

 private:
  void run();

  Send send_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<msg::SpeedCommand> queue_;
  bool stopping_ = false;
  std::thread sender_;
};

}  // namespace skylink::agent
