// What skylink-monitor shows of a UAV, derived only from what the service publishes: its
// registration status (TRANSIENT_LOCAL, so a monitor that starts late knows it) and its latest
// LinkKpi. docs/monitor.md, "UAV states".
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

namespace skylink::monitor {

enum class UavState : std::uint8_t {
  accepted,      // accepted by the service, no KPI yet
  connected,     // flying; its latest segment was mostly at or above the target rate
  disconnected,  // flying; its latest segment ended with no cell, or was mostly below r_t
  done,          // its last segment's KPI came (LinkKpi::done)
  expired,       // the service expired it (REASON_EXPIRED): its agent went silent
  rejected,      // the service refused its registration (any other reason)
  lost,          // the service withdrew its status before the mission was done (it stopped)
};

inline constexpr std::array<UavState, 7> kAllUavStates{
    UavState::accepted, UavState::connected, UavState::disconnected, UavState::done,
    UavState::expired,  UavState::rejected,  UavState::lost};

constexpr std::string_view state_name(UavState state) {
  switch (state) {
    case UavState::accepted:
      return "accepted";
    case UavState::connected:
      return "connected";
    case UavState::disconnected:
      return "disconnected";
    case UavState::done:
      return "done";
    case UavState::expired:
      return "expired";
    case UavState::rejected:
      return "rejected";
    case UavState::lost:
      return "lost";
  }
  return "?";
}

// A UAV still in the air.
constexpr bool is_flying(UavState state) {
  return state == UavState::accepted || state == UavState::connected ||
         state == UavState::disconnected;
}

}  // namespace skylink::monitor
