// validate_scenario(): each range rule on its own, the cross-field rules, non-finite values in
// every numeric field, and that every error is reported, not just the first.
#include "skylink/config/validate_scenario.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <utility>
#include <vector>

#include "config_test_support.hpp"
#include "skylink/config/load_scenario.hpp"

namespace skylink {
namespace {

using test::find_error;
using test::has_error;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(ValidateScenario, DefaultsAreValid) {
  const FieldErrors errors = validate_scenario(Scenario{});
  EXPECT_TRUE(errors.empty()) << format_errors(errors);
}

struct RuleCase {
  const char* name;
  std::function<void(Scenario&)> break_it;
  const char* field;  // the one field the error must name
};

void PrintTo(const RuleCase& rule, std::ostream* os) {
  *os << rule.name;
}

class ValidateRule : public ::testing::TestWithParam<RuleCase> {};

TEST_P(ValidateRule, ReportsExactlyTheBrokenField) {
  Scenario scenario;
  GetParam().break_it(scenario);
  const FieldErrors errors = validate_scenario(scenario);
  ASSERT_EQ(errors.size(), 1u) << format_errors(errors);
  EXPECT_EQ(errors[0].field, GetParam().field) << format_errors(errors);
  EXPECT_FALSE(errors[0].allowed.empty());
}

// One case per rule, each just outside the allowed range (or exactly on an open end).
const RuleCase kRules[] = {
    {"layout_unknown", [](Scenario& s) { s.network.layout = "grid"; }, "network.layout"},
    {"csv_without_file", [](Scenario& s) { s.network.layout = "csv"; }, "network.cells_csv"},
    {"isd_zero", [](Scenario& s) { s.network.isd_m = 0.0; }, "network.isd_m"},
    {"isd_negative", [](Scenario& s) { s.network.isd_m = -1000.0; }, "network.isd_m"},
    {"area_width_zero", [](Scenario& s) { s.network.area_m[0] = 0.0; }, "network.area_m[0]"},
    {"area_height_negative", [](Scenario& s) { s.network.area_m[1] = -1.0; }, "network.area_m[1]"},
    {"bs_height_zero", [](Scenario& s) { s.network.bs_height_m = 0.0; }, "network.bs_height_m"},
    {"bs_height_high", [](Scenario& s) { s.network.bs_height_m = 300.5; }, "network.bs_height_m"},
    {"tx_power_low", [](Scenario& s) { s.network.tx_power_dBm = -30.5; }, "network.tx_power_dBm"},
    {"tx_power_high", [](Scenario& s) { s.network.tx_power_dBm = 80.5; }, "network.tx_power_dBm"},
    {"prb_total_zero", [](Scenario& s) { s.network.prb_total = 0; }, "network.prb_total"},
    {"prb_total_high", [](Scenario& s) { s.network.prb_total = 276; }, "network.prb_total"},
    {"carrier_at_lower_end", [](Scenario& s) { s.network.carrier_GHz = 0.5; },
     "network.carrier_GHz"},
    {"carrier_high", [](Scenario& s) { s.network.carrier_GHz = 28.0; }, "network.carrier_GHz"},
    {"no_sectors", [](Scenario& s) { s.network.sector_azimuths_deg.clear(); },
     "network.sector_azimuths_deg"},
    {"sector_infinite", [](Scenario& s) { s.network.sector_azimuths_deg[2] = kInf; },
     "network.sector_azimuths_deg[2]"},
    {"too_many_hex_sites", [](Scenario& s) { s.network.isd_m = 10.0; }, "network.isd_m"},
    {"elements_zero", [](Scenario& s) { s.antenna.elements = 0; }, "antenna.elements"},
    {"elements_high", [](Scenario& s) { s.antenna.elements = 65; }, "antenna.elements"},
    {"spacing_zero", [](Scenario& s) { s.antenna.spacing_wavelengths = 0.0; },
     "antenna.spacing_wavelengths"},
    {"spacing_high", [](Scenario& s) { s.antenna.spacing_wavelengths = 4.5; },
     "antenna.spacing_wavelengths"},
    {"tilt_negative", [](Scenario& s) { s.antenna.electrical_tilt_deg = -1.0; },
     "antenna.electrical_tilt_deg"},
    {"tilt_high", [](Scenario& s) { s.antenna.electrical_tilt_deg = 181.0; },
     "antenna.electrical_tilt_deg"},
    {"element_gain_high", [](Scenario& s) { s.antenna.element_gain_dBi = 31.0; },
     "antenna.element_gain_dBi"},
    {"vertical_beamwidth_zero", [](Scenario& s) { s.antenna.vertical_beamwidth_deg = 0.0; },
     "antenna.vertical_beamwidth_deg"},
    {"horizontal_beamwidth_high", [](Scenario& s) { s.antenna.horizontal_beamwidth_deg = 361.0; },
     "antenna.horizontal_beamwidth_deg"},
    {"sidelobe_negative", [](Scenario& s) { s.antenna.vertical_sidelobe_dB = -1.0; },
     "antenna.vertical_sidelobe_dB"},
    {"front_back_high", [](Scenario& s) { s.antenna.front_back_ratio_dB = 101.0; },
     "antenna.front_back_ratio_dB"},
    {"nakagami_los_low", [](Scenario& s) { s.channel.nakagami_m_los = 0.49; },
     "channel.nakagami_m_los"},
    {"nakagami_nlos_infinite", [](Scenario& s) { s.channel.nakagami_m_nlos = kInf; },
     "channel.nakagami_m_nlos"},
    {"noise_low", [](Scenario& s) { s.channel.noise_dBm_per_Hz = -221.0; },
     "channel.noise_dBm_per_Hz"},
    {"noise_high", [](Scenario& s) { s.channel.noise_dBm_per_Hz = -99.0; },
     "channel.noise_dBm_per_Hz"},
    {"prb_uav_zero", [](Scenario& s) { s.link.prb_uav = 0; }, "link.prb_uav"},
    {"prb_uav_above_total", [](Scenario& s) { s.link.prb_uav = 51; }, "link.prb_uav"},
    {"prb_bandwidth_zero", [](Scenario& s) { s.link.prb_bandwidth_Hz = 0.0; },
     "link.prb_bandwidth_Hz"},
    {"target_rate_negative", [](Scenario& s) { s.link.target_rate_bps = -1.0; },
     "link.target_rate_bps"},
    {"hysteresis_negative", [](Scenario& s) { s.link.handover_hysteresis_dB = -0.5; },
     "link.handover_hysteresis_dB"},
    {"hysteresis_high", [](Scenario& s) { s.link.handover_hysteresis_dB = 20.5; },
     "link.handover_hysteresis_dB"},
    {"rate_step_zero", [](Scenario& s) { s.link.rate_step = 0.0; }, "link.rate_step"},
    {"rate_step_high", [](Scenario& s) { s.link.rate_step = 2.5; }, "link.rate_step"},
    {"handover_model_unknown", [](Scenario& s) { s.link.handover.model = "a4"; },
     "link.handover.model"},
    {"l1_period_zero", [](Scenario& s) { s.link.handover.l1_period_s = 0.0; },
     "link.handover.l1_period_s"},
    {"l1_period_high", [](Scenario& s) { s.link.handover.l1_period_s = 1.5; },
     "link.handover.l1_period_s"},
    {"l3_period_below_l1", [](Scenario& s) { s.link.handover.l3_period_s = 0.02; },
     "link.handover.l3_period_s"},
    {"l3_period_high", [](Scenario& s) { s.link.handover.l3_period_s = 10.4; },
     "link.handover.l3_period_s"},
    // 0.1 s / 0.04 s = 2.5 L1 periods.
    {"l3_period_not_a_multiple", [](Scenario& s) { s.link.handover.l3_period_s = 0.1; },
     "link.handover.l3_period_s"},
    {"filter_coefficient_10", [](Scenario& s) { s.link.handover.filter_coefficient = 10; },
     "link.handover.filter_coefficient"},
    {"filter_coefficient_negative", [](Scenario& s) { s.link.handover.filter_coefficient = -1; },
     "link.handover.filter_coefficient"},
    {"filter_coefficient_21", [](Scenario& s) { s.link.handover.filter_coefficient = 21; },
     "link.handover.filter_coefficient"},
    {"a3_offset_low", [](Scenario& s) { s.link.handover.a3_offset_dB = -15.5; },
     "link.handover.a3_offset_dB"},
    {"a3_offset_high", [](Scenario& s) { s.link.handover.a3_offset_dB = 15.5; },
     "link.handover.a3_offset_dB"},
    {"a3_hysteresis_negative", [](Scenario& s) { s.link.handover.hysteresis_dB = -0.5; },
     "link.handover.hysteresis_dB"},
    {"a3_hysteresis_high", [](Scenario& s) { s.link.handover.hysteresis_dB = 15.5; },
     "link.handover.hysteresis_dB"},
    {"time_to_trigger_not_in_set", [](Scenario& s) { s.link.handover.time_to_trigger_s = 0.05; },
     "link.handover.time_to_trigger_s"},
    {"time_to_trigger_above_set", [](Scenario& s) { s.link.handover.time_to_trigger_s = 10.24; },
     "link.handover.time_to_trigger_s"},
    {"preparation_negative", [](Scenario& s) { s.link.handover.preparation_s = -0.01; },
     "link.handover.preparation_s"},
    {"execution_high", [](Scenario& s) { s.link.handover.execution_s = 1.5; },
     "link.handover.execution_s"},
    {"ping_pong_negative", [](Scenario& s) { s.link.handover.ping_pong_s = -1.0; },
     "link.handover.ping_pong_s"},
    {"measured_cells_zero", [](Scenario& s) { s.link.handover.measured_cells = 0; },
     "link.handover.measured_cells"},
    {"measured_cells_33", [](Scenario& s) { s.link.handover.measured_cells = 33; },
     "link.handover.measured_cells"},
    {"los_state_distance_zero", [](Scenario& s) { s.link.handover.los_state_distance_m = 0.0; },
     "link.handover.los_state_distance_m"},
    // A bad Qout is reported once; Qin is then checked against its own range only.
    {"q_out_positive", [](Scenario& s) { s.link.handover.rlf.q_out_dB = 0.5; },
     "link.handover.rlf.q_out_dB"},
    {"q_in_equal_to_q_out", [](Scenario& s) { s.link.handover.rlf.q_in_dB = -8.0; },
     "link.handover.rlf.q_in_dB"},
    {"q_in_below_q_out", [](Scenario& s) { s.link.handover.rlf.q_in_dB = -9.0; },
     "link.handover.rlf.q_in_dB"},
    {"q_in_high", [](Scenario& s) { s.link.handover.rlf.q_in_dB = 10.5; },
     "link.handover.rlf.q_in_dB"},
    {"n310_5", [](Scenario& s) { s.link.handover.rlf.n310 = 5; }, "link.handover.rlf.n310"},
    {"n310_zero", [](Scenario& s) { s.link.handover.rlf.n310 = 0; }, "link.handover.rlf.n310"},
    {"n311_7", [](Scenario& s) { s.link.handover.rlf.n311 = 7; }, "link.handover.rlf.n311"},
    {"n311_zero", [](Scenario& s) { s.link.handover.rlf.n311 = 0; }, "link.handover.rlf.n311"},
    {"n311_20", [](Scenario& s) { s.link.handover.rlf.n311 = 20; }, "link.handover.rlf.n311"},
    {"t310_not_in_set", [](Scenario& s) { s.link.handover.rlf.t310_s = 0.3; },
     "link.handover.rlf.t310_s"},
    {"reestablishment_negative", [](Scenario& s) { s.link.handover.rlf.reestablishment_s = -0.1; },
     "link.handover.rlf.reestablishment_s"},
    // The a3 model's fading sums 2m squared Gaussians: m a multiple of 0.5, at most 10.
    {"a3_fading_nakagami_los_2_3",
     [](Scenario& s) {
       s.link.handover.model = "a3";
       s.channel.nakagami_m_los = 2.3;
     },
     "channel.nakagami_m_los"},
    {"a3_fading_nakagami_nlos_10_5",
     [](Scenario& s) {
       s.link.handover.model = "a3";
       s.channel.nakagami_m_nlos = 10.5;
     },
     "channel.nakagami_m_nlos"},
    // 10 000 m at 0.001 m/s is 1e7 s: 2.5e8 L1 steps of 0.04 s, above the 1e8 guard.
    {"a3_too_many_l1_steps",
     [](Scenario& s) {
       s.link.handover.model = "a3";
       s.uav.v_min_mps = 0.001;
     },
     "link.handover.l1_period_s"},
    {"altitude_20", [](Scenario& s) { s.uav.altitude_m = 20.0; }, "uav.altitude_m"},
    {"altitude_at_lower_end", [](Scenario& s) { s.uav.altitude_m = kMinAltitude_m; },
     "uav.altitude_m"},
    {"altitude_301", [](Scenario& s) { s.uav.altitude_m = 301.0; }, "uav.altitude_m"},
    {"altitude_nan", [](Scenario& s) { s.uav.altitude_m = kNan; }, "uav.altitude_m"},
    {"v_min_zero", [](Scenario& s) { s.uav.v_min_mps = 0.0; }, "uav.v_min_mps"},
    {"v_min_above_v_max", [](Scenario& s) { s.uav.v_min_mps = 31.0; }, "uav.v_max_mps"},
    {"v_max_high", [](Scenario& s) { s.uav.v_max_mps = 101.0; }, "uav.v_max_mps"},
    {"v_step_zero", [](Scenario& s) { s.uav.v_step_mps = 0.0; }, "uav.v_step_mps"},
    {"v_step_above_span", [](Scenario& s) { s.uav.v_step_mps = 29.5; }, "uav.v_step_mps"},
    {"too_many_speeds", [](Scenario& s) { s.uav.v_step_mps = 0.001; }, "uav.v_step_mps"},
    {"a_max_zero", [](Scenario& s) { s.uav.a_max_mps2 = 0.0; }, "uav.a_max_mps2"},
    {"blade_power_zero", [](Scenario& s) { s.uav.power.blade_profile_power_W = 0.0; },
     "uav.power.blade_profile_power_W"},
    {"induced_power_negative", [](Scenario& s) { s.uav.power.induced_power_W = -1.0; },
     "uav.power.induced_power_W"},
    {"tip_speed_infinite", [](Scenario& s) { s.uav.power.tip_speed_mps = kInf; },
     "uav.power.tip_speed_mps"},
    {"induced_velocity_zero", [](Scenario& s) { s.uav.power.induced_velocity_mps = 0.0; },
     "uav.power.induced_velocity_mps"},
    {"drag_ratio_zero", [](Scenario& s) { s.uav.power.fuselage_drag_ratio = 0.0; },
     "uav.power.fuselage_drag_ratio"},
    {"air_density_zero", [](Scenario& s) { s.uav.power.air_density_kg_per_m3 = 0.0; },
     "uav.power.air_density_kg_per_m3"},
    {"solidity_zero", [](Scenario& s) { s.uav.power.rotor_solidity = 0.0; },
     "uav.power.rotor_solidity"},
    {"disc_area_zero", [](Scenario& s) { s.uav.power.rotor_disc_area_m2 = 0.0; },
     "uav.power.rotor_disc_area_m2"},
    {"path_length_zero", [](Scenario& s) { s.mission.path_length_m = 0.0; },
     "mission.path_length_m"},
    {"segments_zero", [](Scenario& s) { s.mission.segments = 0; }, "mission.segments"},
    {"segments_high", [](Scenario& s) { s.mission.segments = 1'000'001; }, "mission.segments"},
    {"leg_length_zero", [](Scenario& s) { s.mission.leg_length_m = 0.0; }, "mission.leg_length_m"},
    {"boundary_unknown", [](Scenario& s) { s.mission.boundary = "wrap"; }, "mission.boundary"},
    {"sample_spacing_zero", [](Scenario& s) { s.mission.sample_spacing_m = 0.0; },
     "mission.sample_spacing_m"},
    // 10 000 m / 200 segments = 50 m per segment.
    {"sample_spacing_above_segment", [](Scenario& s) { s.mission.sample_spacing_m = 50.5; },
     "mission.sample_spacing_m"},
    // 10 000 m / 1e-5 m = 1e9 samples, above the 1e8 guard.
    {"too_many_samples", [](Scenario& s) { s.mission.sample_spacing_m = 1e-5; },
     "mission.sample_spacing_m"},
    {"beta_v_negative", [](Scenario& s) { s.learning.beta_v = -0.1; }, "learning.beta_v"},
    {"beta_d_nan", [](Scenario& s) { s.learning.beta_d = kNan; }, "learning.beta_d"},
    {"beta_h_infinite", [](Scenario& s) { s.learning.beta_h = kInf; }, "learning.beta_h"},
    {"beta_p_negative", [](Scenario& s) { s.learning.beta_p = -1.0; }, "learning.beta_p"},
    {"c_zero", [](Scenario& s) { s.learning.c = 0.0; }, "learning.c"},
    {"window_zero", [](Scenario& s) { s.learning.window_segments = 0; },
     "learning.window_segments"},
    {"discount_zero", [](Scenario& s) { s.learning.discount = 0.0; }, "learning.discount"},
    {"discount_high", [](Scenario& s) { s.learning.discount = 1.01; }, "learning.discount"},
    {"weight_negative",
     [](Scenario& s) {
       s.learning.objective_weights = {-0.25, 0.5, 0.5, 0.25};
     },
     "learning.objective_weights[0]"},
    {"weights_sum_high",
     [](Scenario& s) {
       s.learning.objective_weights = {0.3, 0.3, 0.3, 0.3};
     },
     "learning.objective_weights"},
    {"weights_sum_off_by_1e_8",
     [](Scenario& s) {
       s.learning.objective_weights = {0.25, 0.25, 0.25, 0.25 + 1e-8};
     },
     "learning.objective_weights"},
    {"map_step_zero", [](Scenario& s) { s.radio_map.step_m = 0.0; }, "radio_map.step_m"},
    {"map_step_high", [](Scenario& s) { s.radio_map.step_m = 1000.5; }, "radio_map.step_m"},
    // (6000 / 0.5 + 1)^2 = 1.44e8 grid points, above the 1e8 guard.
    {"too_many_map_points", [](Scenario& s) { s.radio_map.step_m = 0.5; }, "radio_map.step_m"},
};

INSTANTIATE_TEST_SUITE_P(EveryRule, ValidateRule, ::testing::ValuesIn(kRules),
                         [](const auto& test_info) { return std::string(test_info.param.name); });

TEST(ValidateScenario, BoundaryValuesAreAccepted) {
  Scenario s;
  s.network.bs_height_m = 300.0;
  s.network.tx_power_dBm = -30.0;
  s.network.prb_total = 1;
  s.link.prb_uav = 1;
  s.network.carrier_GHz = 6.0;
  s.antenna.elements = 64;
  s.antenna.electrical_tilt_deg = 180.0;
  s.channel.nakagami_m_los = 0.5;
  s.channel.noise_dBm_per_Hz = -220.0;
  s.link.handover_hysteresis_dB = 20.0;
  s.link.rate_step = 2.0;
  s.uav.altitude_m = kMaxAltitude_m;
  s.uav.v_max_mps = 100.0;
  s.uav.v_step_mps = 99.0;  // = v_max - v_min
  s.learning.beta_v = 0.0;
  s.learning.discount = 1.0;
  s.learning.objective_weights = {1.0, 0.0, 0.0, 0.0};
  s.mission.sample_spacing_m = 50.0;  // = 10 000 m / 200 segments
  s.radio_map.step_m = 1000.0;
  const FieldErrors errors = validate_scenario(s);
  EXPECT_TRUE(errors.empty()) << format_errors(errors);
}

TEST(ValidateScenario, HandoverBoundaryValuesAreAccepted) {
  // Each edit on its own scenario: some of them exclude each other.
  const std::vector<std::pair<const char*, std::function<void(HandoverConfig&)>>> edges = {
      {"model a3", [](HandoverConfig& h) { h.model = "a3"; }},
      {"l1 0.001, l3 10",
       [](HandoverConfig& h) {
         h.l1_period_s = 0.001;
         h.l3_period_s = 10.0;
       }},
      {"l1 1, l3 = l1",
       [](HandoverConfig& h) {
         h.l1_period_s = 1.0;
         h.l3_period_s = 1.0;
       }},
      {"l3 0.12 = 3 x 0.04", [](HandoverConfig& h) { h.l3_period_s = 0.12; }},
      {"k 0", [](HandoverConfig& h) { h.filter_coefficient = 0; }},
      {"k 9", [](HandoverConfig& h) { h.filter_coefficient = 9; }},
      {"k 11", [](HandoverConfig& h) { h.filter_coefficient = 11; }},
      {"k 19", [](HandoverConfig& h) { h.filter_coefficient = 19; }},
      {"offset -15", [](HandoverConfig& h) { h.a3_offset_dB = -15.0; }},
      {"offset 15", [](HandoverConfig& h) { h.a3_offset_dB = 15.0; }},
      {"hysteresis 15", [](HandoverConfig& h) { h.hysteresis_dB = 15.0; }},
      {"ttt 0", [](HandoverConfig& h) { h.time_to_trigger_s = 0.0; }},
      {"ttt 0.064", [](HandoverConfig& h) { h.time_to_trigger_s = 0.064; }},
      {"ttt 5.12", [](HandoverConfig& h) { h.time_to_trigger_s = 5.12; }},
      {"no delays",
       [](HandoverConfig& h) {
         h.preparation_s = 0.0;
         h.execution_s = 0.0;
         h.ping_pong_s = 0.0;
       }},
      {"longest delays",
       [](HandoverConfig& h) {
         h.preparation_s = 1.0;
         h.execution_s = 1.0;
         h.ping_pong_s = 10.0;
       }},
      {"1 measured cell", [](HandoverConfig& h) { h.measured_cells = 1; }},
      {"32 measured cells", [](HandoverConfig& h) { h.measured_cells = 32; }},
      {"los distance 1000", [](HandoverConfig& h) { h.los_state_distance_m = 1000.0; }},
      {"q_out -20, q_in 10",
       [](HandoverConfig& h) {
         h.rlf.q_out_dB = -20.0;
         h.rlf.q_in_dB = 10.0;
       }},
      {"q_out 0, q_in 0.001",
       [](HandoverConfig& h) {
         h.rlf.q_out_dB = 0.0;
         h.rlf.q_in_dB = 1e-3;
       }},
      {"n310 20, n311 10",
       [](HandoverConfig& h) {
         h.rlf.n310 = 20;
         h.rlf.n311 = 10;
       }},
      {"n310 6, n311 5",
       [](HandoverConfig& h) {
         h.rlf.n310 = 6;
         h.rlf.n311 = 5;
       }},
      {"t310 0", [](HandoverConfig& h) { h.rlf.t310_s = 0.0; }},
      {"t310 2", [](HandoverConfig& h) { h.rlf.t310_s = 2.0; }},
      {"reestablishment 0", [](HandoverConfig& h) { h.rlf.reestablishment_s = 0.0; }},
      {"reestablishment 10", [](HandoverConfig& h) { h.rlf.reestablishment_s = 10.0; }},
  };
  for (const auto& [name, edit] : edges) {
    Scenario s;
    edit(s.link.handover);
    const FieldErrors errors = validate_scenario(s);
    EXPECT_TRUE(errors.empty()) << name << ":\n" << format_errors(errors);
  }
}

TEST(ValidateScenario, NakagamiRuleHoldsOnlyForA3WithFading) {
  Scenario s;
  s.channel.nakagami_m_los = 2.3;
  s.channel.nakagami_m_nlos = 0.75;
  EXPECT_TRUE(validate_scenario(s).empty()) << "the ideal model takes any m >= 0.5";
  s.link.handover.model = "a3";
  s.link.handover.fading = false;
  EXPECT_TRUE(validate_scenario(s).empty()) << "a3 without fading uses no m";
  s.link.handover.fading = true;
  const FieldErrors errors = validate_scenario(s);
  ASSERT_EQ(errors.size(), 2u) << format_errors(errors);
  EXPECT_EQ(find_error(errors, "channel.nakagami_m_los")->to_string(),
            "channel.nakagami_m_los: got 2.3, allowed a multiple of 0.5 up to 10 with "
            "link.handover.model a3 and fading on");
  EXPECT_TRUE(has_error(errors, "channel.nakagami_m_nlos"));
  s.channel.nakagami_m_los = 10.0;
  s.channel.nakagami_m_nlos = 0.5;
  EXPECT_TRUE(validate_scenario(s).empty()) << format_errors(validate_scenario(s));
}

TEST(ValidateScenario, L1StepGuardHoldsOnlyForA3) {
  Scenario s;
  s.uav.v_min_mps = 0.001;
  EXPECT_TRUE(validate_scenario(s).empty()) << format_errors(validate_scenario(s));
  s.link.handover.model = "a3";
  const FieldErrors errors = validate_scenario(s);
  ASSERT_EQ(errors.size(), 1u) << format_errors(errors);
  EXPECT_EQ(errors[0].to_string(),
            "link.handover.l1_period_s: got 0.04, allowed >= 0.1 for this mission.path_length_m "
            "and uav.v_min_mps (at most 1e+08 measurement steps)");
  // 1e7 s in steps of 0.2 s: 5e7 steps.
  s.link.handover.l1_period_s = 0.2;
  EXPECT_TRUE(validate_scenario(s).empty()) << format_errors(validate_scenario(s));
}

TEST(ValidateScenario, HandoverMessagesNameFieldValueAndRange) {
  Scenario s;
  s.link.handover.l3_period_s = 0.1;
  s.link.handover.filter_coefficient = 10;
  s.link.handover.time_to_trigger_s = 0.05;
  s.link.handover.rlf.q_in_dB = -8.0;
  s.link.handover.rlf.n310 = 5;
  s.link.handover.rlf.t310_s = 0.3;
  const FieldErrors errors = validate_scenario(s);
  ASSERT_EQ(errors.size(), 6u) << format_errors(errors);
  EXPECT_EQ(find_error(errors, "link.handover.l3_period_s")->to_string(),
            "link.handover.l3_period_s: got 0.1, allowed a whole multiple of "
            "link.handover.l1_period_s (0.04)");
  EXPECT_EQ(find_error(errors, "link.handover.filter_coefficient")->to_string(),
            "link.handover.filter_coefficient: got 10, allowed one of {0, 1, ..., 9, 11, 13, 15, "
            "17, 19} (TS 36.331)");
  EXPECT_EQ(find_error(errors, "link.handover.time_to_trigger_s")->to_string(),
            "link.handover.time_to_trigger_s: got 0.05, allowed one of {0, 0.04, 0.064, 0.08, "
            "0.1, 0.128, 0.16, 0.256, 0.32, 0.48, 0.512, 0.64, 1.024, 1.28, 2.56, 5.12}");
  EXPECT_EQ(find_error(errors, "link.handover.rlf.q_in_dB")->to_string(),
            "link.handover.rlf.q_in_dB: got -8, allowed (-8, 10]");
  EXPECT_EQ(find_error(errors, "link.handover.rlf.n310")->to_string(),
            "link.handover.rlf.n310: got 5, allowed one of {1, 2, 3, 4, 6, 8, 10, 20} (TS 36.331)");
  EXPECT_EQ(find_error(errors, "link.handover.rlf.t310_s")->to_string(),
            "link.handover.rlf.t310_s: got 0.3, allowed one of {0, 0.05, 0.1, 0.2, 0.5, 1, 2}");
}

TEST(ValidateScenario, WeightsMayMissOneByLessThan1e9) {
  Scenario s;
  s.learning.objective_weights = {0.1, 0.2, 0.3, 0.4 + 1e-12};
  EXPECT_TRUE(validate_scenario(s).empty());
}

TEST(ValidateScenario, EqualSpeedsAcceptAnyPositiveStep) {
  Scenario s;
  s.uav.v_min_mps = 10.0;
  s.uav.v_max_mps = 10.0;
  s.uav.v_step_mps = 5.0;
  EXPECT_TRUE(validate_scenario(s).empty());
}

TEST(ValidateScenario, CsvLayoutWithAFileIsValid) {
  Scenario s;
  s.network.layout = "csv";
  s.network.cells_csv = "cells.csv";
  s.network.isd_m = 1e-3;  // the hex-site guard applies to the hex layout only
  EXPECT_TRUE(validate_scenario(s).empty());
}

TEST(ValidateScenario, DisabledRadioMapSkipsTheGridGuard) {
  Scenario s;
  s.radio_map.enabled = false;
  s.radio_map.step_m = 0.01;
  EXPECT_TRUE(validate_scenario(s).empty());
}

TEST(ValidateScenario, MessagesNameFieldValueAndRange) {
  Scenario s;
  s.uav.altitude_m = 301.0;
  s.link.prb_uav = 60;
  s.learning.discount = 0.0;
  const FieldErrors errors = validate_scenario(s);
  ASSERT_EQ(errors.size(), 3u) << format_errors(errors);
  EXPECT_EQ(find_error(errors, "uav.altitude_m")->to_string(),
            "uav.altitude_m: got 301, allowed (22.5, 300]");
  EXPECT_EQ(find_error(errors, "link.prb_uav")->to_string(),
            "link.prb_uav: got 60, allowed [1, 50]");
  EXPECT_EQ(find_error(errors, "learning.discount")->to_string(),
            "learning.discount: got 0, allowed (0, 1]");
}

TEST(ValidateScenario, ReportsEveryError) {
  Scenario s;
  s.network.isd_m = -1.0;
  s.antenna.elements = 0;
  s.channel.nakagami_m_los = 0.0;
  s.link.rate_step = 0.0;
  s.uav.altitude_m = 10.0;
  s.uav.power.rotor_solidity = -0.05;
  s.mission.boundary = "";
  s.learning.c = -1.0;
  s.radio_map.step_m = -10.0;
  const FieldErrors errors = validate_scenario(s);
  EXPECT_EQ(errors.size(), 9u) << format_errors(errors);
  for (const char* field : {"network.isd_m", "antenna.elements", "channel.nakagami_m_los",
                            "link.rate_step", "uav.altitude_m", "uav.power.rotor_solidity",
                            "mission.boundary", "learning.c", "radio_map.step_m"}) {
    EXPECT_TRUE(has_error(errors, field));
  }
}

TEST(ValidateScenario, BadSpeedBoundsDoNotCascade) {
  Scenario s;
  s.uav.v_min_mps = kNan;  // reported once; v_max and v_step are then checked on their own
  const FieldErrors errors = validate_scenario(s);
  ASSERT_EQ(errors.size(), 1u) << format_errors(errors);
  EXPECT_EQ(errors[0].field, "uav.v_min_mps");
}

// Builds "a:\n  b:\n    c: value\n" from the dotted path "a.b.c".
std::string yaml_setting(const std::string& dotted_path, const std::string& value) {
  std::string yaml;
  std::string indent;
  std::size_t start = 0;
  for (std::size_t dot = dotted_path.find('.'); dot != std::string::npos;
       dot = dotted_path.find('.', start)) {
    yaml += indent + dotted_path.substr(start, dot - start) + ":\n";
    indent += "  ";
    start = dot + 1;
  }
  return yaml + indent + dotted_path.substr(start) + ": " + value + "\n";
}

// For every key that accepts a number (or a list of them), .nan, .inf and -.inf must each be
// refused by validation, naming that key.
TEST(ValidateScenario, NonFiniteValuesAreRefusedInEveryNumericField) {
  const std::vector<std::string> values = {".nan", ".inf", "-.inf"};
  int numeric_keys = 0;
  for (const auto& key : scenario_key_paths()) {
    if (load_scenario_text(yaml_setting(key, "abc")).scenario) continue;  // a string key
    bool numeric = false;
    for (const auto& value : values) {
      // Try the value as a scalar, then as lists of the lengths the scenario uses.
      for (const std::string& text :
           {value, "[" + value + ", " + value + "]", "[1, 1, 1, " + value + "]"}) {
        ScenarioLoad load = load_scenario_text(yaml_setting(key, text));
        if (!load.scenario) continue;
        numeric = true;
        const FieldErrors errors = validate_scenario(*load.scenario);
        const bool named = std::any_of(errors.begin(), errors.end(), [&](const FieldError& e) {
          return e.field.rfind(key, 0) == 0;
        });
        EXPECT_TRUE(named) << key << " = " << text << " passed validation";
        break;
      }
    }
    numeric_keys += numeric ? 1 : 0;
  }
  // 79 keys less the 20 that take no float: layout, cells_csv, prb_total, elements, array_gain,
  // prb_uav, link.handover's model, filter_coefficient, measured_cells, fading, and rlf's
  // enabled, n310, n311, segments, boundary, seed, window_segments, radio_map's enabled,
  // refine and cache_dir; so 59.
  EXPECT_EQ(numeric_keys, 59);
}

TEST(ValidateScenario, A3GuardsNameTheFieldToChange) {
  Scenario s;
  s.link.handover.model = "a3";
  // No L1 period up to 1 s makes a 10 km mission at 1e-6 m/s short enough: the speed is named.
  s.uav.v_min_mps = 1e-6;
  s.uav.v_max_mps = 30.0;
  FieldErrors errors = validate_scenario(s);
  ASSERT_EQ(errors.size(), 1u) << errors[0].field;
  EXPECT_EQ(errors[0].field, "uav.v_min_mps");
  // The neighbour table: at most 1e7 tile corners (a 100 km square has 1.6e7).
  s = Scenario{};
  s.link.handover.model = "a3";
  s.radio_map.enabled = false;
  s.network.isd_m = 5000.0;
  s.network.area_m = {100'000.0, 100'000.0};
  errors = validate_scenario(s);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].field, "network.area_m");
  EXPECT_EQ(errors[0].value, "[1e+05, 1e+05]");
  s.link.handover.model = "ideal";
  EXPECT_TRUE(validate_scenario(s).empty());
}

}  // namespace
}  // namespace skylink
