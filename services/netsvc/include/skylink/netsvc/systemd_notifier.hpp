// What systemd's Type=notify expects of skylink-netsvc (sd_notify(3), libsystemd): READY=1 once
// it serves, a STATUS= line with what it is doing, WATCHDOG=1 pings while the unit has
// WatchdogSec, STOPPING=1 when it stops. Outside systemd (no NOTIFY_SOCKET) every call does
// nothing.
#pragma once

#include <chrono>
#include <optional>
#include <string>

namespace skylink::netsvc {

class SystemdNotifier {
 public:
  SystemdNotifier();

  void ready(const std::string& status);
  void status(const std::string& status);  // also pings the watchdog
  void stopping(const std::string& status);

  // How often to call status() so that the watchdog never fires: half its timeout, at most
  // `longest`; `longest` when there is no watchdog.
  std::chrono::milliseconds ping_period(std::chrono::milliseconds longest) const;
  bool watchdog_enabled() const { return watchdog_.has_value(); }

 private:
  std::optional<std::chrono::microseconds> watchdog_;
};

}  // namespace skylink::netsvc
