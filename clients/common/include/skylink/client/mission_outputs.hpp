// The files of one flown mission, shared by `skylink fly` and `skylink-agent`:
// segments.csv, samples.csv and summary.json.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "skylink/config/scenario.hpp"
#include "skylink/mission/mission_runner.hpp"

namespace skylink::client {

// One row per segment; serving_cells is a ';'-separated list of cell ids.
void write_segments_csv(const std::string& path, const MissionRun& run);

// One row per link sample: t_s,x_m,y_m,speed_mps,serving_cell,sinr_dB,rate_bps,disconnected.
void write_samples_csv(const std::string& path, const std::vector<SampleRecord>& samples);

nlohmann::json mission_summary_json(const MissionRun& run, const Scenario& scenario);

}  // namespace skylink::client
