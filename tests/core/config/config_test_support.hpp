// Shared helpers of the config tests: a field-by-field scenario comparison written out by hand
// (independent of the loader's own field list, so a key the loader forgets shows up here),
// error lookups with readable failure messages, and a scratch directory for files.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "skylink/common/field_error.hpp"
#include "skylink/config/scenario.hpp"

namespace skylink::test {

inline void expect_same_scenario(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.network.layout, b.network.layout);
  EXPECT_EQ(a.network.cells_csv, b.network.cells_csv);
  EXPECT_EQ(a.network.isd_m, b.network.isd_m);
  EXPECT_EQ(a.network.area_m, b.network.area_m);
  EXPECT_EQ(a.network.bs_height_m, b.network.bs_height_m);
  EXPECT_EQ(a.network.tx_power_dBm, b.network.tx_power_dBm);
  EXPECT_EQ(a.network.prb_total, b.network.prb_total);
  EXPECT_EQ(a.network.carrier_GHz, b.network.carrier_GHz);
  EXPECT_EQ(a.network.sector_azimuths_deg, b.network.sector_azimuths_deg);

  EXPECT_EQ(a.antenna.elements, b.antenna.elements);
  EXPECT_EQ(a.antenna.spacing_wavelengths, b.antenna.spacing_wavelengths);
  EXPECT_EQ(a.antenna.electrical_tilt_deg, b.antenna.electrical_tilt_deg);
  EXPECT_EQ(a.antenna.element_gain_dBi, b.antenna.element_gain_dBi);
  EXPECT_EQ(a.antenna.array_gain, b.antenna.array_gain);
  EXPECT_EQ(a.antenna.vertical_beamwidth_deg, b.antenna.vertical_beamwidth_deg);
  EXPECT_EQ(a.antenna.horizontal_beamwidth_deg, b.antenna.horizontal_beamwidth_deg);
  EXPECT_EQ(a.antenna.vertical_sidelobe_dB, b.antenna.vertical_sidelobe_dB);
  EXPECT_EQ(a.antenna.front_back_ratio_dB, b.antenna.front_back_ratio_dB);

  EXPECT_EQ(a.channel.nakagami_m_los, b.channel.nakagami_m_los);
  EXPECT_EQ(a.channel.nakagami_m_nlos, b.channel.nakagami_m_nlos);
  EXPECT_EQ(a.channel.noise_dBm_per_Hz, b.channel.noise_dBm_per_Hz);

  EXPECT_EQ(a.link.prb_uav, b.link.prb_uav);
  EXPECT_EQ(a.link.prb_bandwidth_Hz, b.link.prb_bandwidth_Hz);
  EXPECT_EQ(a.link.target_rate_bps, b.link.target_rate_bps);
  EXPECT_EQ(a.link.handover_hysteresis_dB, b.link.handover_hysteresis_dB);
  EXPECT_EQ(a.link.rate_step, b.link.rate_step);
  const HandoverConfig& ha = a.link.handover;
  const HandoverConfig& hb = b.link.handover;
  EXPECT_EQ(ha.model, hb.model);
  EXPECT_EQ(ha.l1_period_s, hb.l1_period_s);
  EXPECT_EQ(ha.l3_period_s, hb.l3_period_s);
  EXPECT_EQ(ha.filter_coefficient, hb.filter_coefficient);
  EXPECT_EQ(ha.a3_offset_dB, hb.a3_offset_dB);
  EXPECT_EQ(ha.hysteresis_dB, hb.hysteresis_dB);
  EXPECT_EQ(ha.time_to_trigger_s, hb.time_to_trigger_s);
  EXPECT_EQ(ha.preparation_s, hb.preparation_s);
  EXPECT_EQ(ha.execution_s, hb.execution_s);
  EXPECT_EQ(ha.ping_pong_s, hb.ping_pong_s);
  EXPECT_EQ(ha.measured_cells, hb.measured_cells);
  EXPECT_EQ(ha.fading, hb.fading);
  EXPECT_EQ(ha.los_state_distance_m, hb.los_state_distance_m);
  EXPECT_EQ(ha.rlf.enabled, hb.rlf.enabled);
  EXPECT_EQ(ha.rlf.q_out_dB, hb.rlf.q_out_dB);
  EXPECT_EQ(ha.rlf.q_in_dB, hb.rlf.q_in_dB);
  EXPECT_EQ(ha.rlf.n310, hb.rlf.n310);
  EXPECT_EQ(ha.rlf.n311, hb.rlf.n311);
  EXPECT_EQ(ha.rlf.t310_s, hb.rlf.t310_s);
  EXPECT_EQ(ha.rlf.reestablishment_s, hb.rlf.reestablishment_s);

  EXPECT_EQ(a.uav.altitude_m, b.uav.altitude_m);
  EXPECT_EQ(a.uav.v_min_mps, b.uav.v_min_mps);
  EXPECT_EQ(a.uav.v_max_mps, b.uav.v_max_mps);
  EXPECT_EQ(a.uav.v_step_mps, b.uav.v_step_mps);
  EXPECT_EQ(a.uav.a_max_mps2, b.uav.a_max_mps2);
  EXPECT_EQ(a.uav.power.blade_profile_power_W, b.uav.power.blade_profile_power_W);
  EXPECT_EQ(a.uav.power.induced_power_W, b.uav.power.induced_power_W);
  EXPECT_EQ(a.uav.power.tip_speed_mps, b.uav.power.tip_speed_mps);
  EXPECT_EQ(a.uav.power.induced_velocity_mps, b.uav.power.induced_velocity_mps);
  EXPECT_EQ(a.uav.power.fuselage_drag_ratio, b.uav.power.fuselage_drag_ratio);
  EXPECT_EQ(a.uav.power.air_density_kg_per_m3, b.uav.power.air_density_kg_per_m3);
  EXPECT_EQ(a.uav.power.rotor_solidity, b.uav.power.rotor_solidity);
  EXPECT_EQ(a.uav.power.rotor_disc_area_m2, b.uav.power.rotor_disc_area_m2);

  EXPECT_EQ(a.mission.path_length_m, b.mission.path_length_m);
  EXPECT_EQ(a.mission.segments, b.mission.segments);
  EXPECT_EQ(a.mission.leg_length_m, b.mission.leg_length_m);
  EXPECT_EQ(a.mission.boundary, b.mission.boundary);
  EXPECT_EQ(a.mission.sample_spacing_m, b.mission.sample_spacing_m);
  EXPECT_EQ(a.mission.seed, b.mission.seed);

  EXPECT_EQ(a.learning.beta_v, b.learning.beta_v);
  EXPECT_EQ(a.learning.beta_d, b.learning.beta_d);
  EXPECT_EQ(a.learning.beta_h, b.learning.beta_h);
  EXPECT_EQ(a.learning.beta_p, b.learning.beta_p);
  EXPECT_EQ(a.learning.beta_hof, b.learning.beta_hof);
  EXPECT_EQ(a.learning.beta_pp, b.learning.beta_pp);
  EXPECT_EQ(a.learning.c, b.learning.c);
  EXPECT_EQ(a.learning.window_segments, b.learning.window_segments);
  EXPECT_EQ(a.learning.discount, b.learning.discount);
  EXPECT_EQ(a.learning.objective_weights, b.learning.objective_weights);

  EXPECT_EQ(a.radio_map.enabled, b.radio_map.enabled);
  EXPECT_EQ(a.radio_map.step_m, b.radio_map.step_m);
  EXPECT_EQ(a.radio_map.refine, b.radio_map.refine);
  EXPECT_EQ(a.radio_map.cache_dir, b.radio_map.cache_dir);
}

// The error for `field`, or nullptr.
inline const FieldError* find_error(const FieldErrors& errors, std::string_view field) {
  for (const auto& error : errors) {
    if (error.field == field) return &error;
  }
  return nullptr;
}

// Passes when some error names exactly `field`; the failure message lists what was reported.
inline ::testing::AssertionResult has_error(const FieldErrors& errors, std::string_view field) {
  if (find_error(errors, field) != nullptr) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "no error for " << field << "; errors were:\n"
         << (errors.empty() ? std::string("(none)") : format_errors(errors));
}

// A fresh directory for one test, removed afterwards.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            (std::string("skylink_config_") + std::to_string(::getpid()) + "_" +
             info->test_suite_name() + "_" + info->name());
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

  // Writes `text` to `name` inside the directory and returns the file's path.
  std::string write(const std::string& name, const std::string& text) const {
    const auto file = path_ / name;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
    return file.string();
  }

 private:
  std::filesystem::path path_;
};

inline std::string paper_yaml_path() {
  return SKYLINK_SOURCE_DIR "/deploy/config/paper.yaml";
}

}  // namespace skylink::test
