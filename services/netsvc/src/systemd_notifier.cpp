#include "skylink/netsvc/systemd_notifier.hpp"

#include <systemd/sd-daemon.h>

#include <algorithm>
#include <cstdint>

#include "skylink/netsvc/loggers.hpp"

namespace skylink::netsvc {

namespace {

void notify(const std::string& message) {
  // 0: not run by systemd (no NOTIFY_SOCKET); < 0: the socket refused, worth a line.
  if (const int r = sd_notify(0, message.c_str()); r < 0) {
    logger(kNetsvcLog)->warn("systemd: sd_notify failed: error {}", -r);
  }
}

}  // namespace

SystemdNotifier::SystemdNotifier() {
  std::uint64_t usec = 0;
  if (sd_watchdog_enabled(0, &usec) > 0 && usec > 0) {
    watchdog_ = std::chrono::microseconds(usec);
  }
}

void SystemdNotifier::ready(const std::string& status) {
  notify("READY=1\nSTATUS=" + status);
}

void SystemdNotifier::status(const std::string& status) {
  notify((watchdog_ ? "WATCHDOG=1\nSTATUS=" : "STATUS=") + status);
}

void SystemdNotifier::stopping(const std::string& status) {
  notify("STOPPING=1\nSTATUS=" + status);
}

std::chrono::milliseconds SystemdNotifier::ping_period(std::chrono::milliseconds longest) const {
  if (!watchdog_) return longest;
  const auto half = std::chrono::duration_cast<std::chrono::milliseconds>(*watchdog_ / 2);
  return std::clamp(half, std::chrono::milliseconds(100), longest);
}

}  // namespace skylink::netsvc
