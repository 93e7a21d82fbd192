// The service's subsystem loggers (spdlog): "netsvc" (lifecycle, summary), "registry"
// (registrations, UAV states, rejections), "worker" (segments), "dds" (the DDS edge, shared
// with dds/). Messages are key=value with the entity first: "uav=17 seg=3: ...".
#pragma once

#include <spdlog/common.h>
#include <spdlog/logger.h>

#include <memory>
#include <string>

namespace skylink::netsvc {

inline constexpr const char* kNetsvcLog = "netsvc";
inline constexpr const char* kRegistryLog = "registry";
inline constexpr const char* kWorkerLog = "worker";
inline constexpr const char* kDdsLog = "dds";

// The registered logger of that name, or a new stderr logger registered under it.
std::shared_ptr<spdlog::logger> logger(const std::string& name);

// Sets the level of the four subsystem loggers (creating them if needed).
void set_log_level(spdlog::level::level_enum level);

}  // namespace skylink::netsvc
