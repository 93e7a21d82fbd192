#include "skylink/agent/agent_logger.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <mutex>

namespace skylink::agent {

std::shared_ptr<spdlog::logger> agent_logger() {
  static std::mutex mutex;
  const std::lock_guard lock(mutex);
  if (auto logger = spdlog::get("agent")) return logger;
  return spdlog::stderr_color_mt("agent");
}

}  // namespace skylink::agent
