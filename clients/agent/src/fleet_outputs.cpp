#include "skylink/agent/fleet_outputs.hpp"

#include <fstream>
#include <stdexcept>

#include "skylink/agent/uav_ids.hpp"
#include "skylink/client/mission_outputs.hpp"
#include "skylink/client/output_files.hpp"
#include "skylink/common/csv.hpp"
#include "skylink/mission/objective.hpp"

namespace skylink::agent {
namespace {

// Reasons are free text; fleet.csv has no quoting, so commas and line breaks are replaced.
std::string csv_safe(std::string text) {
  for (char& c : text) {
    if (c == ',' || c == '\n' || c == '\r') c = ';';
  }
  return text;
}

}  // namespace

std::string uav_folder_name(std::uint32_t uav_id) {
  return "uav-" + std::to_string(uav_id);
}

void write_uav_outputs(const std::string& dir, const UavResult& result, const Scenario& scenario) {
  const std::string folder = dir + "/" + uav_folder_name(result.uav_id);
  client::ensure_directory(folder);
  client::write_segments_csv(folder + "/segments.csv", result.run);
  Scenario flown = scenario;
  flown.mission.seed = result.rd_seed;
  nlohmann::json summary = client::mission_summary_json(result.run, flown);
  summary["compute_s"] = result.flight_wall_s;
  client::write_json_file(folder + "/summary.json", summary);
}

std::string fleet_csv_header() {
  return "uav_id,rd_seed,policy,state,failure,reason_code,segments_done,segments,travel_time_s,"
         "distance_m,energy_J,mean_power_W,disconnected_s,handovers,ho_rate_per_s,"
         "ho_rate_per_km,mean_speed_mps,reason";
}

void write_fleet_csv(const std::string& path, const std::vector<UavResult>& results) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << fleet_csv_header() << '\n';
  for (const UavResult& r : results) {
    const MissionSummary& s = r.run.summary;
    out << r.uav_id << ',' << r.rd_seed << ',' << r.run.policy << ',' << to_string(r.state) << ','
        << to_string(r.failure.kind) << ',' << r.failure.reason_code << ',' << s.segments << ','
        << r.segments_planned << ',' << format_number(s.travel_time_s) << ','
        << format_number(s.distance_m) << ',' << format_number(s.energy_J) << ','
        << format_number(s.mean_power_W) << ',' << format_number(s.disconnected_s) << ','
        << s.handovers << ',' << format_number(s.ho_rate_per_s) << ','
        << format_number(s.ho_rate_per_km) << ',' << format_number(s.mean_speed_mps) << ','
        << csv_safe(r.failure.reason) << '\n';
  }
  if (!out) throw std::runtime_error("cannot write " + path);
}

nlohmann::json fleet_json(const std::vector<UavResult>& results, const AgentProfile& profile,
                          const FleetConfig& config) {
  std::vector<MissionSummary> done;
  std::vector<std::uint32_t> done_ids;
  nlohmann::json failed = nlohmann::json::array();
  double energy_J = 0.0, speed_mps = 0.0, ho_per_km = 0.0;
  // The longest wait for a KPI of any UAV, and the flights taken over by a new service.
  nlohmann::json longest_gap = {{"s", 0.0}, {"uav_id", nullptr}, {"segment", nullptr}};
  std::uint64_t resumes = 0;
  for (const UavResult& r : results) {
    resumes += r.resumes;
    if (r.longest_kpi_gap_s > longest_gap["s"].get<double>()) {
      longest_gap = {
          {"s", r.longest_kpi_gap_s}, {"uav_id", r.uav_id}, {"segment", r.longest_gap_segment}};
    }
    if (r.state == UavState::done) {
      done.push_back(r.run.summary);
      done_ids.push_back(r.uav_id);
      energy_J += r.run.summary.energy_J;
      speed_mps += r.run.summary.mean_speed_mps;
      ho_per_km += r.run.summary.ho_rate_per_km;
    } else {
      failed.push_back({{"uav_id", r.uav_id},
                        {"rd_seed", r.rd_seed},
                        {"state", to_string(r.state)},
                        {"failure", to_string(r.failure.kind)},
                        {"reason_code", r.failure.reason_code},
                        {"reason", r.failure.reason},
                        {"segments_done", r.run.segments.size()}});
    }
  }
  const IndicatorMeans means = mean_indicators(done);
  const double n = done.empty() ? 1.0 : static_cast<double>(done.size());
  const LearningConfig& l = profile.scenario.learning;
  return {{"policy", profile.policy.text},
          {"uav_ids", format_uav_ids(config.uav_ids)},
          {"seed_base", config.seed_base},
          {"uavs", results.size()},
          {"done", done.size()},
          {"failed", results.size() - done.size()},
          {"done_uav_ids", format_uav_ids(done_ids)},
          {"mean_over_done",
           {{"travel_time_s", means.travel_time_s},
            {"mean_power_W", means.mean_power_W},
            {"disconnected_s", means.disconnected_s},
            {"ho_rate_per_s", means.ho_rate_per_s},
            {"energy_J", energy_J / n},
            {"mean_speed_mps", speed_mps / n},
            {"ho_rate_per_km", ho_per_km / n}}},
          {"learning",
           {{"beta_v", l.beta_v},
            {"beta_d", l.beta_d},
            {"beta_h", l.beta_h},
            {"beta_p", l.beta_p},
            {"c", l.c}}},
          {"failed_uavs", failed},
          {"longest_kpi_gap", longest_gap},
          {"resumes", resumes}};
}

void write_fleet_outputs(const std::string& dir, const std::vector<UavResult>& results,
                         const AgentProfile& profile, const FleetConfig& config) {
  client::ensure_directory(dir);
  client::write_effective_scenario(dir, profile.scenario);
  for (const UavResult& r : results) {
    if (r.state == UavState::done) write_uav_outputs(dir, r, profile.scenario);
  }
  write_fleet_csv(dir + "/fleet.csv", results);
  client::write_json_file(dir + "/fleet.json", fleet_json(results, profile, config));
}

}  // namespace skylink::agent
