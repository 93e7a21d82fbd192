#include "skylink/monitor/kpi_format.hpp"

namespace skylink::monitor {

nlohmann::ordered_json kpi_to_json(const msg::LinkKpi& k) {
  return {{"uav_id", k.uav_id()},
          {"segment_index", k.segment_index()},
          {"x_m", k.x_m()},
          {"y_m", k.y_m()},
          {"z_m", k.z_m()},
          {"serving_cell", k.serving_cell()},
          {"mean_sinr_dB", k.mean_sinr_dB()},
          {"mean_rate_bps", k.mean_rate_bps()},
          {"rho_d", k.rho_d()},
          {"ho_count_segment", k.ho_count_segment()},
          {"ho_count_total", k.ho_count_total()},
          {"ho_failures_segment", k.ho_failures_segment()},
          {"rlf_count_segment", k.rlf_count_segment()},
          {"ping_pongs_segment", k.ping_pongs_segment()},
          {"interruption_s", k.interruption_s()},
          {"mean_power_W", k.mean_power_W()},
          {"energy_J", k.energy_J()},
          {"duration_s", k.duration_s()},
          {"distance_m", k.distance_m()},
          {"next_v_lo_mps", k.next_v_lo_mps()},
          {"next_v_hi_mps", k.next_v_hi_mps()},
          {"done", k.done()}};
}

std::string kpi_to_yaml(const msg::LinkKpi& kpi) {
  std::string out;
  const nlohmann::ordered_json fields = kpi_to_json(kpi);  // items() does not keep it alive
  for (const auto& [key, value] : fields.items()) {
    out += key;
    out += ": ";
    out += value.dump();
    out += '\n';
  }
  out += "---\n";
  return out;
}

}  // namespace skylink::monitor
