#include "skylink/monitor/web_api.hpp"

#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>

#include "skylink/monitor/kpi_format.hpp"

namespace skylink::monitor {

namespace {

template <class T>
std::optional<T> parse_unsigned(const std::string& text) {
  T value{};
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc{} || end != text.data() + text.size()) return std::nullopt;
  return value;
}

HttpResponse bad_request(const std::string& what) {
  return {400, "application/json", nlohmann::ordered_json{{"error", what}}.dump()};
}

nlohmann::ordered_json state_names() {
  nlohmann::ordered_json names = nlohmann::ordered_json::array();
  for (const UavState s : kAllUavStates) names.push_back(std::string(state_name(s)));
  return names;
}

}  // namespace

void WebApi::set_rates(const FleetRates& rates) {
  const std::lock_guard lock(rates_mutex_);
  rates_ = rates;
}

HttpResponse WebApi::fleet(const HttpRequest& request) const {
  const std::string since_text = query_value(request.query, "since");
  std::uint64_t since = 0;
  if (!since_text.empty()) {
    const auto parsed = parse_unsigned<std::uint64_t>(since_text);
    if (!parsed) return bad_request("since=" + since_text + ": not a revision (0..2^64-1)");
    since = *parsed;
  }
  const FleetDelta delta = view_.delta_since(since);
  const StateCounts counts = view_.state_counts();
  const FleetCounters counters = view_.counters();
  FleetRates rates;
  {
    const std::lock_guard lock(rates_mutex_);
    rates = rates_;
  }
  nlohmann::ordered_json by_state;
  std::size_t uavs = 0;
  for (const UavState s : kAllUavStates) {
    by_state[std::string(state_name(s))] = counts[static_cast<std::size_t>(s)];
    uavs += counts[static_cast<std::size_t>(s)];
  }
  // Dots as arrays, [uav_id, state index, x_m, y_m] (metres, rounded), or [uav_id, state index]
  // before the first KPI: 10,000 UAVs in about 190 kB. The revision comes first, so that a
  // client can read it without parsing the dots.
  nlohmann::ordered_json dots = nlohmann::ordered_json::array();
  for (const UavDot& d : delta.dots) {
    nlohmann::ordered_json dot = {d.uav_id, static_cast<int>(d.state)};
    if (d.positioned) {
      dot.push_back(std::lround(d.x_m));
      dot.push_back(std::lround(d.y_m));
    }
    dots.push_back(std::move(dot));
  }
  const nlohmann::ordered_json out{
      {"revision", delta.revision},
      {"full", delta.full},
      {"states", state_names()},
      {"uavs", uavs},
      {"counts", by_state},
      {"rates", {{"kpis_per_s", rates.kpis_per_s}, {"sample_modulus", rates.sample_modulus}}},
      {"kpis", counters.kpis},
      {"removed", delta.removed},
      {"dots", dots}};
  return {200, "application/json", out.dump()};
}

HttpResponse WebApi::uav(const HttpRequest& request) const {
  const std::string id_text = query_value(request.query, "id");
  const auto id = parse_unsigned<std::uint32_t>(id_text);
  if (!id) return bad_request("id=" + id_text + ": not a uav_id (0..4294967295)");
  const std::optional<UavView> found = view_.uav(*id);
  if (!found) {
    return {404, "application/json",
            nlohmann::ordered_json{{"error", "uav " + id_text + " is not known to the monitor"}}
                .dump()};
  }
  if (on_follow_) on_follow_(*id);
  const UavView& u = *found;
  nlohmann::ordered_json segment = nlohmann::ordered_json::array(),
                         sinr = nlohmann::ordered_json::array(),
                         rate = nlohmann::ordered_json::array(),
                         speed = nlohmann::ordered_json::array(),
                         handovers = nlohmann::ordered_json::array();
  for (const SegmentPoint& p : u.history) {
    segment.push_back(p.segment_index);
    sinr.push_back(p.mean_sinr_dB);
    rate.push_back(p.mean_rate_bps);
    speed.push_back(p.mean_speed_mps);
    handovers.push_back(p.ho_count_total);
  }
  const nlohmann::ordered_json out{
      {"uav_id", u.uav_id},
      {"state", std::string(state_name(u.state))},
      {"reason_code", u.reason_code},
      {"reason", u.reason},
      {"segments", u.segments},
      {"kpis_heard", u.kpis_heard},
      {"kpis_missed", u.kpis_missed},
      {"disconnected_s", u.disconnected_s},
      {"latest",
       u.latest ? nlohmann::ordered_json(kpi_to_json(*u.latest)) : nlohmann::ordered_json()},
      {"history",
       {{"segment_index", segment},
        {"mean_sinr_dB", sinr},
        {"mean_rate_bps", rate},
        {"mean_speed_mps", speed},
        {"ho_count_total", handovers}}}};
  return {200, "application/json", out.dump()};
}

}  // namespace skylink::monitor
