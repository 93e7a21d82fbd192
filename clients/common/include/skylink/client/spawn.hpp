// Starting another program without a shell: the arguments go to it as they are, so no file
// name is ever parsed by /bin/sh (a quote or a ';' in a path is just a character).
#pragma once

#include <sys/types.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace skylink::client {

struct SpawnOptions {
  std::string output_path;             // stdout and stderr to this file (truncated); "" = below
  bool stdout_to_stderr = false;       // with no output_path: stdout goes to this stderr
  std::string working_dir;             // "" = this process's
  std::vector<std::string> extra_env;  // "NAME=value", replacing a variable of that name
  bool search_path = false;            // argv[0] is looked up on PATH when it has no '/'
};

// The program could not be started; error_code is the errno (ENOENT: no such program).
class SpawnError : public std::runtime_error {
 public:
  SpawnError(const std::string& program, int error_code);
  int error_code() const { return error_code_; }

 private:
  int error_code_;
};

// Starts argv[0] with argv and this process's environment plus extra_env. The child starts
// with no signal blocked, whatever this process blocks (take_stop_signals). Returns its pid;
// throws SpawnError.
pid_t spawn_process(const std::vector<std::string>& argv, const SpawnOptions& options = {});

// Waits for the end of pid: its exit code, or 128 + the signal that ended it; -1 when pid is
// no child of this process.
int wait_process(pid_t pid);

}  // namespace skylink::client
