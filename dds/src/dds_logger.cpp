#include "skylink/dds/dds_logger.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <mutex>

namespace skylink::dds {

std::shared_ptr<spdlog::logger> dds_logger() {
  static std::mutex mutex;
  const std::lock_guard lock(mutex);
  if (auto logger = spdlog::get("dds")) {
    return logger;
  }
  return spdlog::stderr_color_mt("dds");
}

}  // namespace skylink::dds
