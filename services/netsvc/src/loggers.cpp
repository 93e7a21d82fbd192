#include "skylink/netsvc/loggers.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <mutex>

#include "skylink/dds/dds_logger.hpp"

namespace skylink::netsvc {

std::shared_ptr<spdlog::logger> logger(const std::string& name) {
  if (name == kDdsLog) return dds::dds_logger();  // one "dds" logger, whoever makes it first
  static std::mutex mutex;
  const std::lock_guard lock(mutex);
  if (auto existing = spdlog::get(name)) return existing;
  return spdlog::stderr_color_mt(name);
}

void set_log_level(spdlog::level::level_enum level) {
  for (const char* name : {kNetsvcLog, kRegistryLog, kWorkerLog, kDdsLog}) {
    logger(name)->set_level(level);
  }
}

}  // namespace skylink::netsvc
