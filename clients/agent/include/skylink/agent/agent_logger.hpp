// The "agent" logger of skylink-agent: messages in key=value form, entity first
// ("uav=17 seg=3: ...").
#pragma once

#include <spdlog/logger.h>

#include <memory>

namespace skylink::agent {

// The registered spdlog logger named "agent", or a stderr logger created on first use.
std::shared_ptr<spdlog::logger> agent_logger();

}  // namespace skylink::agent
