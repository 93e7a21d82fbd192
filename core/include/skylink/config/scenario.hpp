// The scenario: every model parameter, as plain structs with the paper's defaults
// (paper Table I and the assumptions of docs/model.md). Parsing lives in config/load_scenario.hpp and the
// semantic checks in config/validate_scenario.hpp; nothing here checks anything.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace skylink {

struct NetworkConfig {
  std::string layout = "hex";  // "hex" (generated) or "csv" (read from cells_csv)
  std::string cells_csv;       // cell plan, used when layout == "csv"
  double isd_m = 1000.0;       // inter-site distance (paper Table I)
  std::array<double, 2> area_m{6000.0, 6000.0};  // width (x) and height (y), centred on 0
  double bs_height_m = 25.0;                     // paper Table I
  double tx_power_dBm = 46.0;                    // per cell, over all PRBs (paper Table I)
  int prb_total = 50;                            // n_t: 10 MHz LTE
  double carrier_GHz = 2.0;                      // f_c (paper Table I)
  std::vector<double> sector_azimuths_deg{30.0, 150.0, 270.0};  // CCW from +x (east)
};

// TR 36.873 Table 7.1-1 element pattern and the vertical ULA of the paper.
struct AntennaConfig {
  int elements = 8;                    // N vertical elements
  double spacing_wavelengths = 0.5;    // element spacing / lambda
  double electrical_tilt_deg = 102.0;  // theta_t, zenith convention: 90 = horizon
  double element_gain_dBi = 8.0;       // G_E,max
  bool array_gain = false;             // add 10 log10 N to the normalised array factor
  double vertical_beamwidth_deg = 65.0;      // theta_3dB
  double horizontal_beamwidth_deg = 65.0;    // phi_3dB
  double vertical_sidelobe_dB = 30.0;        // SLA_v
  double front_back_ratio_dB = 30.0;         // A_m
};

struct ChannelConfig {
  double nakagami_m_los = 3.0;
  double nakagami_m_nlos = 1.0;
  double noise_dBm_per_Hz = -174.0;  // paper Table I: -204 dBW/Hz, no noise figure
};

// Radio link monitoring (TS 36.133 Section 7.6, TS 36.331 Section 5.3.11; values of
// TR 36.839 Section 5.2). Off: no radio link failure and no handover failure.
struct RadioLinkFailureConfig {
  bool enabled = true;
  double q_out_dB = -8.0;           // out-of-sync below this wideband SINR
  double q_in_dB = -6.0;            // in-sync above it
  int n310 = 1;                     // consecutive out-of-sync indications that start T310
  int n311 = 1;                     // consecutive in-sync indications that stop it
  double t310_s = 1.0;              // expiry: radio link failure
  double reestablishment_s = 0.5;   // failure to data on the best cell again (assumption)
};

// How the UAV changes cell (docs/model.md Section 10). "ideal": the strongest mean cell at
// every sample (the paper). "a3": measurements in time, L3 filter, event A3 with
// time-to-trigger, preparation and execution, radio link failure (TS 36.331, TR 36.839).
struct HandoverConfig {
  std::string model = "ideal";
  double l1_period_s = 0.04;        // L1 measurement sampling (TR 36.839)
  double l3_period_s = 0.2;         // L3 filtering and event evaluation (TR 36.839)
  int filter_coefficient = 4;       // k of TS 36.331 5.5.3.2; 0 = filter off
  double a3_offset_dB = 2.0;        // Off of TS 36.331 5.5.4.4
  double hysteresis_dB = 0.0;       // Hys of TS 36.331 5.5.4.4
  double time_to_trigger_s = 0.16;  // one of TS 36.331's TimeToTrigger values
  double preparation_s = 0.05;      // trigger to execution (TR 36.839)
  double execution_s = 0.04;        // interruption while the UAV moves to the target
  double ping_pong_s = 1.0;         // T_pp of TR 36.839
  int measured_cells = 8;           // strongest cells measured besides the serving one
  bool fading = true;               // Nakagami-m fast fading on every measurement
  double los_state_distance_m = 50.0;  // LoS state correlation distance (TR 38.901 UMa)
  RadioLinkFailureConfig rlf;
};

struct LinkConfig {
  int prb_uav = 1;                      // n_u
  double prb_bandwidth_Hz = 180'000.0;  // W per PRB
  double target_rate_bps = 100'000.0;   // r_t (paper Table I)
  double handover_hysteresis_dB = 0.0;  // A3-style offset; 0 = always the strongest cell
  double rate_step = 0.75;              // trapezoid step in u = ln z for the ergodic rate
  HandoverConfig handover;
};

// Zeng, Xu, Zhang, "Energy minimization for wireless communication with rotary-wing UAV",
// IEEE TWC 18(4), 2019, Table I.
struct PowerConfig {
  double blade_profile_power_W = 79.856;    // P_0 = delta/8 rho s A Omega^3 R^3
  double induced_power_W = 88.628;          // P_i = (1 + k) W^1.5 / sqrt(2 rho A)
  double tip_speed_mps = 120.0;             // U_tip
  double induced_velocity_mps = 4.03;       // v_0, mean rotor induced velocity in hover
  double fuselage_drag_ratio = 0.6;         // d_0
  double air_density_kg_per_m3 = 1.225;     // rho
  double rotor_solidity = 0.05;             // s
  double rotor_disc_area_m2 = 0.503;        // A
};

struct UavConfig {
  double altitude_m = 150.0;  // paper Table I
  double v_min_mps = 1.0;
  double v_max_mps = 30.0;
  double v_step_mps = 1.0;
  double a_max_mps2 = 5.0;
  PowerConfig power;
};

// The paper leaves the mission open; docs/model.md explains these defaults.
struct MissionConfig {
  double path_length_m = 10'000.0;
  int segments = 200;                // m
  double leg_length_m = 1'000.0;     // straight leg of the random-direction pattern
  std::string boundary = "reflect";  // "reflect" or "redraw" at the area edge
  double sample_spacing_m = 1.0;     // link samples along the path
  std::uint64_t seed = 1;
};

// Reward of the paper's Eq. (reward) and the UCB exploration constant of Eq. (UCB).
struct LearningConfig {
  double beta_v = 1.0;
  double beta_d = 1.0;
  double beta_h = 1.0;
  double beta_p = 1.0;
  // Skylink's extension for the a3 handover model: the reward loses beta_hof per handover
  // failure and beta_pp per ping-pong of the segment. 0 (the default) is the paper's reward.
  double beta_hof = 0.0;
  double beta_pp = 0.0;
  double c = 1.0;
  int window_segments = 50;    // sliding-window UCB
  double discount = 0.95;      // discounted UCB
  std::array<double, 4> objective_weights{0.25, 0.25, 0.25, 0.25};  // a_1..a_4 of f
};

// Precomputed link state on a grid per altitude, used for missions (see docs/model.md).
struct RadioMapConfig {
  bool enabled = true;
  double step_m = 5.0;
  // true: squares on a cell border or a coverage-hole edge are resolved by the border table
  // (border_table.hpp) and smooth squares interpolated bicubically; false: bilinear squares
  // and the exact model on every sample at a border (the map before the border table).
  bool refine = true;
  std::string cache_dir;  // "" = $XDG_CACHE_HOME/skylink or ~/.cache/skylink; "none" = no disk cache
};

struct Scenario {
  NetworkConfig network;
  AntennaConfig antenna;
  ChannelConfig channel;
  LinkConfig link;
  UavConfig uav;
  MissionConfig mission;
  LearningConfig learning;
  RadioMapConfig radio_map;
};

}  // namespace skylink
