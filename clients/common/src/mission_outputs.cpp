#include "skylink/client/mission_outputs.hpp"

#include <fstream>
#include <stdexcept>

#include "skylink/common/csv.hpp"

namespace skylink::client {
namespace {

std::ofstream open_or_throw(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  return out;
}

}  // namespace

void write_segments_csv(const std::string& path, const MissionRun& run) {
  std::ofstream out = open_or_throw(path);
  out << "segment,arm,entry_speed_mps,speed_mps,start_time_s,duration_s,distance_m,energy_J,"
         "mean_power_W,disconnected_s,rho_d,ho_count,ho_total,ho_failures,rlf_count,ping_pongs,"
         "interruption_s,mean_sinr_dB,mean_rate_bps,reward,mean_ho_per_segment,end_x_m,end_y_m,"
         "serving_cells\n";
  for (std::size_t k = 0; k < run.segments.size(); ++k) {
    const SegmentResult& s = run.segments[k];
    std::string cells;
    for (std::size_t c = 0; c < s.serving_cells.size(); ++c) {
      if (c > 0) cells += ';';
      cells += std::to_string(s.serving_cells[c]);
    }
    out << s.index << ',' << s.arm << ',' << format_number(s.entry_speed_mps) << ','
        << format_number(s.speed_mps) << ',' << format_number(s.start_time_s) << ','
        << format_number(s.duration_s) << ',' << format_number(s.distance_m) << ','
        << format_number(s.energy_J) << ',' << format_number(s.mean_power_W) << ','
        << format_number(s.disconnected_s) << ',' << format_number(s.rho_d) << ',' << s.ho_count
        << ',' << s.ho_total << ',' << s.ho_failures << ',' << s.rlf_count << ',' << s.ping_pongs
        << ',' << format_number(s.interruption_s) << ',' << format_number(s.mean_sinr_dB) << ','
        << format_number(s.mean_rate_bps) << ',' << format_number(run.rewards[k]) << ','
        << format_number(run.mean_handovers[k]) << ',' << format_number(s.end_position.x_m) << ','
        << format_number(s.end_position.y_m) << ',' << cells << '\n';
  }
  if (!out) throw std::runtime_error("cannot write " + path);
}

void write_samples_csv(const std::string& path, const std::vector<SampleRecord>& samples) {
  std::ofstream out = open_or_throw(path);
  out << "t_s,x_m,y_m,speed_mps,serving_cell,sinr_dB,rate_bps,disconnected\n";
  for (const SampleRecord& s : samples) {
    out << format_number(s.t_s) << ',' << format_number(s.x_m) << ',' << format_number(s.y_m) << ','
        << format_number(s.speed_mps) << ',' << s.serving_cell << ',' << format_number(s.sinr_dB)
        << ',' << format_number(s.rate_bps) << ',' << (s.disconnected ? 1 : 0) << '\n';
  }
  if (!out) throw std::runtime_error("cannot write " + path);
}

nlohmann::json mission_summary_json(const MissionRun& run, const Scenario& scenario) {
  const MissionSummary& s = run.summary;
  const LearningConfig& l = scenario.learning;
  return {{"policy", run.policy},
          {"seed", run.seed},
          {"segments", s.segments},
          {"distance_m", s.distance_m},
          {"travel_time_s", s.travel_time_s},
          {"energy_J", s.energy_J},
          {"mean_power_W", s.mean_power_W},
          {"disconnected_s", s.disconnected_s},
          {"handovers", s.handovers},
          {"ho_rate_per_s", s.ho_rate_per_s},
          {"ho_rate_per_km", s.ho_rate_per_km},
          {"mean_speed_mps", s.mean_speed_mps},
          {"ho_failures", s.ho_failures},
          {"rlfs", s.rlfs},
          {"ping_pongs", s.ping_pongs},
          {"interruption_s", s.interruption_s},
          {"altitude_m", scenario.uav.altitude_m},
          {"learning",
           {{"beta_v", l.beta_v},
            {"beta_d", l.beta_d},
            {"beta_h", l.beta_h},
            {"beta_p", l.beta_p},
            {"beta_hof", l.beta_hof},
            {"beta_pp", l.beta_pp},
            {"c", l.c}}}};
}

}  // namespace skylink::client
