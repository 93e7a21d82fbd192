// CPU time and memory of a process: our own (getrusage) or another one's (/proc/<pid>).
#pragma once

#include <sys/types.h>

#include <optional>

namespace skylink::stress {

struct ProcessUsage {
  double cpu_s = 0.0;         // user + system
  double rss_kib = 0.0;       // resident now
  double peak_rss_kib = 0.0;  // high-water mark
};

ProcessUsage own_usage();
// From /proc/<pid>/stat and /proc/<pid>/status; nullopt if the process is gone.
std::optional<ProcessUsage> process_usage(pid_t pid);

}  // namespace skylink::stress
