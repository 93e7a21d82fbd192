#include <spdlog/spdlog.h>

#include "commands.hpp"
#include "skylink/common/field_error.hpp"

namespace skylink::cli {

int run_command(const char* name, const std::function<void()>& body) {
  try {
    body();
    return 0;
  } catch (const InputError& e) {
    spdlog::error("{}: {} bad input field(s):", name, e.errors().size());
    for (const auto& error : e.errors()) spdlog::error("  {}", error.to_string());
    return 2;
  } catch (const std::exception& e) {
    spdlog::error("{}: {}", name, e.what());
    return 1;
  }
}

}  // namespace skylink::cli
