// The "dds" logger: the subsystem logger of the DDS edge (participant and QoS handling).
#pragma once

#include <spdlog/logger.h>

#include <memory>

namespace skylink::dds {

// The spdlog logger named "dds": the registered one if the program made it, else a stderr
// logger created on first use.
std::shared_ptr<spdlog::logger> dds_logger();

}  // namespace skylink::dds
