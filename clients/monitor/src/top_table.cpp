#include "skylink/monitor/top_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <tuple>

namespace skylink::monitor {

std::optional<TopSort> parse_top_sort(std::string_view text) {
  if (text == "sinr") return TopSort::sinr;
  if (text == "disconnected") return TopSort::disconnected;
  if (text == "handovers") return TopSort::handovers;
  if (text == "uav") return TopSort::uav;
  return std::nullopt;
}

namespace {

// The sort key: smaller comes first. UAVs with no KPI yet go last, whatever the order.
std::tuple<bool, double, std::uint32_t> sort_key(const UavView& u, TopSort sort) {
  const bool no_kpi = !u.latest.has_value();
  switch (sort) {
    case TopSort::sinr:
      return {no_kpi, no_kpi ? 0.0 : u.latest->mean_sinr_dB(), u.uav_id};
    case TopSort::disconnected:
      return {no_kpi, -u.disconnected_s, u.uav_id};
    case TopSort::handovers:
      return {no_kpi, no_kpi ? 0.0 : -static_cast<double>(u.latest->ho_count_total()), u.uav_id};
    case TopSort::uav:
      break;
  }
  return {false, 0.0, u.uav_id};
}

std::string or_dash(bool known, const std::string& text) {
  return known ? text : "-";
}

}  // namespace

std::string render_top(std::vector<UavView> uavs, const StateCounts& counts,
                       const FleetRates& rates, TopSort sort, std::size_t rows) {
  std::stable_sort(uavs.begin(), uavs.end(), [sort](const UavView& a, const UavView& b) {
    return sort_key(a, sort) < sort_key(b, sort);
  });
  std::string out = fmt::format("UAVs {}:", uavs.size());
  for (const UavState state : kAllUavStates) {
    out += fmt::format(" {} {}", state_name(state), counts[static_cast<std::size_t>(state)]);
  }
  out += fmt::format(" | KPIs {:.0f}/s, sample 1 in {}\n", rates.kpis_per_s, rates.sample_modulus);
  out += fmt::format("{:>6} {:<12} {:>9} {:>5} {:>8} {:>11} {:>6} {:>8} {:>5} {:>9} {:>8} {:>8}\n",
                     "uav", "state", "segment", "cell", "SINR dB", "rate kbit/s", "rho_D", "T_D s",
                     "HOs", "speed m/s", "x m", "y m");
  const std::size_t shown = std::min(rows, uavs.size());
  for (std::size_t i = 0; i < shown; ++i) {
    const UavView& u = uavs[i];
    const bool k = u.latest.has_value();
    const msg::LinkKpi kpi = k ? *u.latest : msg::LinkKpi{};
    const std::string segment = k ? fmt::format("{}/{}", kpi.segment_index() + 1, u.segments)
                                  : fmt::format("-/{}", u.segments);
    const std::string cell =
        kpi.serving_cell() == msg::NO_CELL ? "none" : std::to_string(kpi.serving_cell());
    out += fmt::format(
        "{:>6} {:<12} {:>9} {:>5} {:>8} {:>11} {:>6} {:>8.1f} {:>5} {:>9} {:>8} {:>8}\n", u.uav_id,
        state_name(u.state), segment, or_dash(k, cell),
        or_dash(k, fmt::format("{:.1f}", kpi.mean_sinr_dB())),
        or_dash(k, fmt::format("{:.1f}", kpi.mean_rate_bps() / 1e3)),
        or_dash(k, fmt::format("{:.2f}", kpi.rho_d())), u.disconnected_s,
        or_dash(k, std::to_string(kpi.ho_count_total())),
        or_dash(k, fmt::format("{:.1f}", mean_speed_mps(kpi))),
        or_dash(k, fmt::format("{:.0f}", kpi.x_m())), or_dash(k, fmt::format("{:.0f}", kpi.y_m())));
  }
  if (shown < uavs.size()) out += fmt::format("({} more)\n", uavs.size() - shown);
  return out;
}

}  // namespace skylink::monitor
