// The one list of scenario keys: each struct of skylink/config/scenario.hpp with its YAML key
// names, in file order. The reader, the writer and the key listing all walk this list, so a key
// is spelled in exactly one place. A visitor provides
//   field(const char* key, T& member)            for every leaf member, and
//   section(const char* key, Struct& member)     for a nested struct (it calls visit_fields).
#pragma once

#include "skylink/config/scenario.hpp"

namespace skylink::config_detail {

template <class Visitor>
void visit_fields(NetworkConfig& c, Visitor& v) {
  v.field("layout", c.layout);
  v.field("cells_csv", c.cells_csv);
  v.field("isd_m", c.isd_m);
  v.field("area_m", c.area_m);
  v.field("bs_height_m", c.bs_height_m);
  v.field("tx_power_dBm", c.tx_power_dBm);
  v.field("prb_total", c.prb_total);
  v.field("carrier_GHz", c.carrier_GHz);
  v.field("sector_azimuths_deg", c.sector_azimuths_deg);
}

template <class Visitor>
void visit_fields(AntennaConfig& c, Visitor& v) {
  v.field("elements", c.elements);
  v.field("spacing_wavelengths", c.spacing_wavelengths);
  v.field("electrical_tilt_deg", c.electrical_tilt_deg);
  v.field("element_gain_dBi", c.element_gain_dBi);
  v.field("array_gain", c.array_gain);
  v.field("vertical_beamwidth_deg", c.vertical_beamwidth_deg);
  v.field("horizontal_beamwidth_deg", c.horizontal_beamwidth_deg);
  v.field("vertical_sidelobe_dB", c.vertical_sidelobe_dB);
  v.field("front_back_ratio_dB", c.front_back_ratio_dB);
}

template <class Visitor>
void visit_fields(ChannelConfig& c, Visitor& v) {
  v.field("nakagami_m_los", c.nakagami_m_los);
  v.field("nakagami_m_nlos", c.nakagami_m_nlos);
  v.field("noise_dBm_per_Hz", c.noise_dBm_per_Hz);
}

template <class Visitor>
void visit_fields(RadioLinkFailureConfig& c, Visitor& v) {
  v.field("enabled", c.enabled);
  v.field("q_out_dB", c.q_out_dB);
  v.field("q_in_dB", c.q_in_dB);
  v.field("n310", c.n310);
  v.field("n311", c.n311);
  v.field("t310_s", c.t310_s);
  v.field("reestablishment_s", c.reestablishment_s);
}

template <class Visitor>
void visit_fields(HandoverConfig& c, Visitor& v) {
  v.field("model", c.model);
  v.field("l1_period_s", c.l1_period_s);
  v.field("l3_period_s", c.l3_period_s);
  v.field("filter_coefficient", c.filter_coefficient);
  v.field("a3_offset_dB", c.a3_offset_dB);
  v.field("hysteresis_dB", c.hysteresis_dB);
  v.field("time_to_trigger_s", c.time_to_trigger_s);
  v.field("preparation_s", c.preparation_s);
  v.field("execution_s", c.execution_s);
  v.field("ping_pong_s", c.ping_pong_s);
  v.field("measured_cells", c.measured_cells);
  v.field("fading", c.fading);
  v.field("los_state_distance_m", c.los_state_distance_m);
  v.section("rlf", c.rlf);
}

template <class Visitor>
void visit_fields(LinkConfig& c, Visitor& v) {
  v.field("prb_uav", c.prb_uav);
  v.field("prb_bandwidth_Hz", c.prb_bandwidth_Hz);
  v.field("target_rate_bps", c.target_rate_bps);
  v.field("handover_hysteresis_dB", c.handover_hysteresis_dB);
  v.field("rate_step", c.rate_step);
  v.section("handover", c.handover);
}

template <class Visitor>
void visit_fields(PowerConfig& c, Visitor& v) {
  v.field("blade_profile_power_W", c.blade_profile_power_W);
  v.field("induced_power_W", c.induced_power_W);
  v.field("tip_speed_mps", c.tip_speed_mps);
  v.field("induced_velocity_mps", c.induced_velocity_mps);
  v.field("fuselage_drag_ratio", c.fuselage_drag_ratio);
  v.field("air_density_kg_per_m3", c.air_density_kg_per_m3);
  v.field("rotor_solidity", c.rotor_solidity);
  v.field("rotor_disc_area_m2", c.rotor_disc_area_m2);
}

template <class Visitor>
void visit_fields(UavConfig& c, Visitor& v) {
  v.field("altitude_m", c.altitude_m);
  v.field("v_min_mps", c.v_min_mps);
  v.field("v_max_mps", c.v_max_mps);
  v.field("v_step_mps", c.v_step_mps);
  v.field("a_max_mps2", c.a_max_mps2);
  v.section("power", c.power);
}

template <class Visitor>
void visit_fields(MissionConfig& c, Visitor& v) {
  v.field("path_length_m", c.path_length_m);
  v.field("segments", c.segments);
  v.field("leg_length_m", c.leg_length_m);
  v.field("boundary", c.boundary);
  v.field("sample_spacing_m", c.sample_spacing_m);
  v.field("seed", c.seed);
}

template <class Visitor>
void visit_fields(LearningConfig& c, Visitor& v) {
  v.field("beta_v", c.beta_v);
  v.field("beta_d", c.beta_d);
  v.field("beta_h", c.beta_h);
  v.field("beta_p", c.beta_p);
  v.field("beta_hof", c.beta_hof);
  v.field("beta_pp", c.beta_pp);
  v.field("c", c.c);
  v.field("window_segments", c.window_segments);
  v.field("discount", c.discount);
  v.field("objective_weights", c.objective_weights);
}

template <class Visitor>
void visit_fields(RadioMapConfig& c, Visitor& v) {
  v.field("enabled", c.enabled);
  v.field("step_m", c.step_m);
  v.field("refine", c.refine);
  v.field("cache_dir", c.cache_dir);
}

template <class Visitor>
void visit_fields(Scenario& s, Visitor& v) {
  v.section("network", s.network);
  v.section("antenna", s.antenna);
  v.section("channel", s.channel);
  v.section("link", s.link);
  v.section("uav", s.uav);
  v.section("mission", s.mission);
  v.section("learning", s.learning);
  v.section("radio_map", s.radio_map);
}

}  // namespace skylink::config_detail
