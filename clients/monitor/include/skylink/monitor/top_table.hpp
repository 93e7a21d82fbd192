// The terminal table of `skylink-monitor top`: a fleet line (UAVs by state, rates) and one row
// per UAV, sorted so that the UAVs an operator should look at come first.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "skylink/monitor/fleet_view.hpp"

namespace skylink::monitor {

enum class TopSort {
  sinr,          // lowest latest mean SINR first
  disconnected,  // longest disconnected time T_D first
  handovers,     // most handovers first
  uav,           // ascending uav_id
};

// "sinr", "disconnected", "handovers", "uav"; nullopt for anything else.
std::optional<TopSort> parse_top_sort(std::string_view text);
inline constexpr const char* kTopSortChoices = "sinr, disconnected, handovers or uav";

struct FleetRates {
  double kpis_per_s = 0.0;           // [1/s] the fleet's, estimated from the monitor's sample
  std::uint32_t sample_modulus = 1;  // the monitor hears one per-UAV KPI in this many
};

// Sorts `uavs` (ties by uav_id) and renders the table with at most `rows` UAV rows.
std::string render_top(std::vector<UavView> uavs, const StateCounts& counts,
                       const FleetRates& rates, TopSort sort, std::size_t rows);

}  // namespace skylink::monitor
