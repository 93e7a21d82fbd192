// What skylink-agent leaves in its --out folder:
//   uav-<id>/segments.csv, uav-<id>/summary.json  each finished UAV, in the `skylink fly` format
//   fleet.csv   one row per UAV (done or not): state, failure, summary
//   fleet.json  counts of done/failed UAVs and the mean PIs over the done ones
//   scenario.yaml  the effective scenario (overrides applied)
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "skylink/agent/agent_profile.hpp"
#include "skylink/agent/fleet_agent.hpp"

namespace skylink::agent {

// "uav-17"
std::string uav_folder_name(std::uint32_t uav_id);

// segments.csv and summary.json of one done UAV, as `skylink fly` writes them
// (clients/common mission_outputs); summary.json's compute_s is the UAV's flight wall time.
void write_uav_outputs(const std::string& dir, const UavResult& result, const Scenario& scenario);

// The header line of fleet.csv, without the newline.
std::string fleet_csv_header();
void write_fleet_csv(const std::string& path, const std::vector<UavResult>& results);
nlohmann::json fleet_json(const std::vector<UavResult>& results, const AgentProfile& profile,
                          const FleetConfig& config);

// All of the above into `dir` (created if needed); per-UAV folders only for done UAVs.
void write_fleet_outputs(const std::string& dir, const std::vector<UavResult>& results,
                         const AgentProfile& profile, const FleetConfig& config);

}  // namespace skylink::agent
