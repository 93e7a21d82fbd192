// Child processes of the coordinator: started with their output in a log file, polled,
// signalled, and reaped with a bounded wait.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace skylink::stress {

class ChildProcess {
 public:
  // Starts argv[0] with argv and this process's environment plus `extra_env` ("NAME=value",
  // replacing a variable of the same name); stdout and stderr go to log_path. Throws
  // std::runtime_error.
  ChildProcess(const std::vector<std::string>& argv, const std::string& log_path,
               const std::vector<std::string>& extra_env = {});
  ~ChildProcess();  // a child still running is killed (SIGKILL) and reaped
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  // The exit status once it ended (exit code, or 128 + signal); nullopt while it runs.
  std::optional<int> poll();
  void signal(int sig) const;
  // Waits up to `limit` for the end; nullopt if it still runs.
  std::optional<int> wait_for(std::chrono::milliseconds limit);
  // SIGTERM, then SIGKILL after `grace`; the exit status.
  int stop(std::chrono::milliseconds grace);

 private:
  pid_t pid_ = -1;
  std::optional<int> status_;
};

// True once `needle` appears in the file; polls until `limit` or until `child` ends.
bool wait_for_text(const std::string& path, const std::string& needle, ChildProcess& child,
                   std::chrono::milliseconds limit);

}  // namespace skylink::stress
