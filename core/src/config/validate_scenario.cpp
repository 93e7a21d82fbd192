// Every scenario field against its physical range, and the cross-field rules. Ranges come from
// the paper, the standards the model follows, or an assumption of docs/model.md; docs/config.md
// lists them. A few "resource guards" refuse values that would make a run allocate or loop without
// bound.
#include "skylink/config/validate_scenario.hpp"

#include <cmath>
#include <numeric>
#include <utility>

#include "number_text.hpp"
#include "range_check.hpp"
#include "skylink/handover/neighbour_table.hpp"

namespace skylink {

namespace {

using config_detail::format_double;
using config_detail::RangeCheck;

// TS 38.211 Section 4.4.2: a carrier holds at most 275 resource blocks.
constexpr int kMaxPrbs = 275;
constexpr double kMaxBsHeight_m = 300.0;
constexpr double kMaxSpeed_mps = 100.0;
constexpr int kMaxSegments = 1'000'000;
constexpr double kWeightSumTolerance = 1e-9;
// Resource guards: far above any sensible run, low enough to refuse runaway values.
constexpr double kMaxHexSites = 1e5;
constexpr double kMaxSpeeds = 1e4;
constexpr double kMaxMissionSamples = 1e8;
constexpr double kMaxRadioMapPoints = 1e8;
constexpr double kMaxL1Steps = 1e8;
constexpr double kMaxNeighbourCorners = 1e7;
constexpr double kMinL1Period_s = 0.001;
constexpr double kMaxL1Period_s = 1.0;
constexpr int kMaxMeasuredCells = 32;

void check_network(const NetworkConfig& n, RangeCheck& check) {
  const bool hex = check.one_of("network.layout", n.layout, {"hex", "csv"}) && n.layout == "hex";
  if (n.layout == "csv" && n.cells_csv.empty()) {
    check.fail("network.cells_csv", "", "a cell plan file when network.layout is csv");
  }
  const bool isd_ok = check.positive("network.isd_m", n.isd_m);
  const bool width_ok = check.positive("network.area_m[0]", n.area_m[0]);
  const bool height_ok = check.positive("network.area_m[1]", n.area_m[1]);
  if (hex && isd_ok && width_ok && height_ok) {
    // A hexagonal site covers sqrt(3)/2 ISD^2 of ground.
    const double site_area_m2 = std::sqrt(3.0) / 2.0 * n.isd_m * n.isd_m;
    const double area_m2 = n.area_m[0] * n.area_m[1];
    if (area_m2 / site_area_m2 > kMaxHexSites) {
      const double min_isd_m = std::sqrt(area_m2 / (std::sqrt(3.0) / 2.0 * kMaxHexSites));
      check.fail("network.isd_m", format_double(n.isd_m),
                 ">= " + format_double(min_isd_m) + " for this network.area_m (at most " +
                     format_double(kMaxHexSites) + " hex sites)");
    }
  }
  check.open_closed("network.bs_height_m", n.bs_height_m, 0.0, kMaxBsHeight_m);
  check.closed("network.tx_power_dBm", n.tx_power_dBm, -30.0, 80.0);
  check.integer("network.prb_total", n.prb_total, 1, kMaxPrbs);
  // TR 36.777 Annex B calibrates the UMa-AV channel for 0.5-6 GHz (via TR 36.873).
  check.open_closed("network.carrier_GHz", n.carrier_GHz, 0.5, 6.0);
  if (n.sector_azimuths_deg.empty()) {
    check.fail("network.sector_azimuths_deg", "[]", "at least one sector azimuth");
  }
  for (std::size_t i = 0; i < n.sector_azimuths_deg.size(); ++i) {
    check.finite("network.sector_azimuths_deg[" + std::to_string(i) + "]",
                 n.sector_azimuths_deg[i]);
  }
}

// TR 36.873 Table 7.1-1 pattern parameters.
void check_antenna(const AntennaConfig& a, RangeCheck& check) {
  check.integer("antenna.elements", a.elements, 1, 64);
  check.open_closed("antenna.spacing_wavelengths", a.spacing_wavelengths, 0.0, 4.0);
  check.closed("antenna.electrical_tilt_deg", a.electrical_tilt_deg, 0.0, 180.0);
  check.closed("antenna.element_gain_dBi", a.element_gain_dBi, -10.0, 30.0);
  check.open_closed("antenna.vertical_beamwidth_deg", a.vertical_beamwidth_deg, 0.0, 360.0);
  check.open_closed("antenna.horizontal_beamwidth_deg", a.horizontal_beamwidth_deg, 0.0, 360.0);
  check.closed("antenna.vertical_sidelobe_dB", a.vertical_sidelobe_dB, 0.0, 100.0);
  check.closed("antenna.front_back_ratio_dB", a.front_back_ratio_dB, 0.0, 100.0);
}

void check_channel(const ChannelConfig& c, RangeCheck& check) {
  // The Nakagami shape is m >= 1/2 by definition (Nakagami 1960).
  check.at_least("channel.nakagami_m_los", c.nakagami_m_los, 0.5);
  check.at_least("channel.nakagami_m_nlos", c.nakagami_m_nlos, 0.5);
  check.closed("channel.noise_dBm_per_Hz", c.noise_dBm_per_Hz, -220.0, -100.0);
}

void check_link(const LinkConfig& l, int prb_total, RangeCheck& check) {
  const int max_prbs = prb_total >= 1 && prb_total <= kMaxPrbs ? prb_total : kMaxPrbs;
  check.integer("link.prb_uav", l.prb_uav, 1, max_prbs);
  check.positive("link.prb_bandwidth_Hz", l.prb_bandwidth_Hz);
  check.positive("link.target_rate_bps", l.target_rate_bps);
  check.closed("link.handover_hysteresis_dB", l.handover_hysteresis_dB, 0.0, 20.0);
  check.open_closed("link.rate_step", l.rate_step, 0.0, 2.0);
}

// Radio link monitoring: TS 36.331 Section 6.3.6 (RLF-TimersAndConstants) enumerates T310,
// N310 and N311; Qout and Qin of TS 36.133 Section 7.6 are SINR thresholds, Qin above Qout.
void check_rlf(const RadioLinkFailureConfig& r, RangeCheck& check) {
  if (check.closed("link.handover.rlf.q_out_dB", r.q_out_dB, -20.0, 0.0)) {
    check.open_closed("link.handover.rlf.q_in_dB", r.q_in_dB, r.q_out_dB, 10.0);
  } else {
    check.closed("link.handover.rlf.q_in_dB", r.q_in_dB, -20.0, 10.0);
  }
  if (!(r.n310 == 1 || r.n310 == 2 || r.n310 == 3 || r.n310 == 4 || r.n310 == 6 || r.n310 == 8 ||
        r.n310 == 10 || r.n310 == 20)) {
    check.fail("link.handover.rlf.n310", std::to_string(r.n310),
               "one of {1, 2, 3, 4, 6, 8, 10, 20} (TS 36.331)");
  }
  if (!(r.n311 >= 1 && (r.n311 <= 6 || r.n311 == 8 || r.n311 == 10))) {
    check.fail("link.handover.rlf.n311", std::to_string(r.n311),
               "one of {1, 2, 3, 4, 5, 6, 8, 10} (TS 36.331)");
  }
  check.one_of("link.handover.rlf.t310_s", r.t310_s, {0.0, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0});
  check.closed("link.handover.rlf.reestablishment_s", r.reestablishment_s, 0.0, 10.0);
}

// The a3 model (docs/model.md Section 10): TS 36.331 enumerates filterCoefficient and
// TimeToTrigger and bounds a3-Offset to [-15, 15] dB and Hysteresis to [0, 15] dB.
void check_handover(const HandoverConfig& h, const Scenario& s, RangeCheck& check) {
  check.one_of("link.handover.model", h.model, {"ideal", "a3"});
  const bool l1_ok =
      check.closed("link.handover.l1_period_s", h.l1_period_s, kMinL1Period_s, kMaxL1Period_s);
  if (l1_ok && check.closed("link.handover.l3_period_s", h.l3_period_s, h.l1_period_s, 10.0)) {
    const double ratio = h.l3_period_s / h.l1_period_s;
    if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio) {
      check.fail(
          "link.handover.l3_period_s", format_double(h.l3_period_s),
          "a whole multiple of link.handover.l1_period_s (" + format_double(h.l1_period_s) + ")");
    }
  } else if (!l1_ok) {
    check.closed("link.handover.l3_period_s", h.l3_period_s, kMinL1Period_s, 10.0);
  }
  const int k = h.filter_coefficient;
  if (!(k >= 0 && (k <= 9 || (k <= 19 && k % 2 == 1)))) {
    check.fail("link.handover.filter_coefficient", std::to_string(k),
               "one of {0, 1, ..., 9, 11, 13, 15, 17, 19} (TS 36.331)");
  }
  check.closed("link.handover.a3_offset_dB", h.a3_offset_dB, -15.0, 15.0);
  check.closed("link.handover.hysteresis_dB", h.hysteresis_dB, 0.0, 15.0);
  check.one_of("link.handover.time_to_trigger_s", h.time_to_trigger_s,
               {0.0, 0.04, 0.064, 0.08, 0.1, 0.128, 0.16, 0.256, 0.32, 0.48, 0.512, 0.64, 1.024,
                1.28, 2.56, 5.12});
  check.closed("link.handover.preparation_s", h.preparation_s, 0.0, 1.0);
  check.closed("link.handover.execution_s", h.execution_s, 0.0, 1.0);
  check.closed("link.handover.ping_pong_s", h.ping_pong_s, 0.0, 10.0);
  check.integer("link.handover.measured_cells", h.measured_cells, 1, kMaxMeasuredCells);
  check.open_closed("link.handover.los_state_distance_m", h.los_state_distance_m, 0.0, 1000.0);
  check_rlf(h.rlf, check);
  if (h.model != "a3") return;
  // The a3 model's fading sums 2m squared Gaussians (handover/fading_process.hpp).
  for (const auto& [field, m] : {std::pair{"channel.nakagami_m_los", s.channel.nakagami_m_los},
                                 std::pair{"channel.nakagami_m_nlos", s.channel.nakagami_m_nlos}}) {
    // A non-finite or too small m is already reported by check_channel.
    if (h.fading && std::isfinite(m) && m >= 0.5 &&
        !(std::abs(2.0 * m - std::round(2.0 * m)) < 1e-9 && m <= 10.0)) {
      check.fail(field, format_double(m),
                 "a multiple of 0.5 up to 10 with link.handover.model a3 and fading on");
    }
  }
  // Resource guard: the neighbour table evaluates the network at every corner of its 25 m
  // tiles (mission_world.cpp).
  const auto& area = s.network.area_m;
  if (std::isfinite(area[0]) && std::isfinite(area[1]) && area[0] > 0.0 && area[1] > 0.0) {
    const double corners = (std::ceil(area[0] / kNeighbourTile_m) + 1.0) *
                           (std::ceil(area[1] / kNeighbourTile_m) + 1.0);
    if (corners > kMaxNeighbourCorners) {
      std::string value = "[";
      value.append(format_double(area[0])).append(", ").append(format_double(area[1])).append("]");
      check.fail("network.area_m", std::move(value),
                 "at most " + format_double(kMaxNeighbourCorners) +
                     " corners of 25 m tiles with link.handover.model a3 (about 79 km square)");
    }
  }
  // Resource guard: the slowest mission takes path / v_min seconds, one step per L1 period.
  // Bad path lengths and speeds are reported on their own fields.
  const double path_m = s.mission.path_length_m, v_min_mps = s.uav.v_min_mps;
  if (!(l1_ok && std::isfinite(path_m) && path_m > 0.0 && std::isfinite(v_min_mps) &&
        v_min_mps > 0.0)) {
    return;
  }
  if (path_m / v_min_mps / h.l1_period_s > kMaxL1Steps) {
    const std::string why = " (at most " + format_double(kMaxL1Steps) + " measurement steps)";
    const double min_l1_s = path_m / v_min_mps / kMaxL1Steps;
    if (min_l1_s <= kMaxL1Period_s) {
      check.fail("link.handover.l1_period_s", format_double(h.l1_period_s),
                 ">= " + format_double(min_l1_s) +
                     " for this mission.path_length_m and uav.v_min_mps" + why);
    } else {
      check.fail("uav.v_min_mps", format_double(v_min_mps),
                 ">= " + format_double(path_m / (kMaxL1Steps * h.l1_period_s)) +
                     " for this mission.path_length_m with link.handover.model a3" + why);
    }
  }
}

// Zeng et al. 2019 Table I: every parameter of the propulsion model is a positive quantity.
void check_power(const PowerConfig& p, RangeCheck& check) {
  check.positive("uav.power.blade_profile_power_W", p.blade_profile_power_W);
  check.positive("uav.power.induced_power_W", p.induced_power_W);
  check.positive("uav.power.tip_speed_mps", p.tip_speed_mps);
  check.positive("uav.power.induced_velocity_mps", p.induced_velocity_mps);
  check.positive("uav.power.fuselage_drag_ratio", p.fuselage_drag_ratio);
  check.positive("uav.power.air_density_kg_per_m3", p.air_density_kg_per_m3);
  check.positive("uav.power.rotor_solidity", p.rotor_solidity);
  check.positive("uav.power.rotor_disc_area_m2", p.rotor_disc_area_m2);
}

void check_uav(const UavConfig& u, RangeCheck& check) {
  check.open_closed("uav.altitude_m", u.altitude_m, kMinAltitude_m, kMaxAltitude_m);
  const bool v_min_ok = check.positive("uav.v_min_mps", u.v_min_mps);
  // A bad v_min is reported once, on v_min; v_max is then checked on its own.
  const bool v_max_ok = v_min_ok
                            ? check.closed("uav.v_max_mps", u.v_max_mps, u.v_min_mps, kMaxSpeed_mps)
                            : check.open_closed("uav.v_max_mps", u.v_max_mps, 0.0, kMaxSpeed_mps);
  if (v_min_ok && v_max_ok && u.v_max_mps > u.v_min_mps) {
    const double span_mps = u.v_max_mps - u.v_min_mps;
    if (check.open_closed("uav.v_step_mps", u.v_step_mps, 0.0, span_mps) &&
        span_mps / u.v_step_mps + 1.0 > kMaxSpeeds) {
      check.fail("uav.v_step_mps", format_double(u.v_step_mps),
                 ">= " + format_double(span_mps / (kMaxSpeeds - 1.0)) + " (at most " +
                     format_double(kMaxSpeeds) + " speeds)");
    }
  } else {
    check.positive("uav.v_step_mps", u.v_step_mps);
  }
  check.positive("uav.a_max_mps2", u.a_max_mps2);
  check_power(u.power, check);
}

void check_mission(const MissionConfig& m, RangeCheck& check) {
  const bool length_ok = check.positive("mission.path_length_m", m.path_length_m);
  const bool segments_ok = check.integer("mission.segments", m.segments, 1, kMaxSegments);
  check.positive("mission.leg_length_m", m.leg_length_m);
  check.one_of("mission.boundary", m.boundary, {"reflect", "redraw"});
  if (!(length_ok && segments_ok)) {
    check.positive("mission.sample_spacing_m", m.sample_spacing_m);
    return;
  }
  // Every segment must hold at least one link sample.
  const double segment_m = m.path_length_m / m.segments;
  if (check.open_closed("mission.sample_spacing_m", m.sample_spacing_m, 0.0, segment_m) &&
      m.path_length_m / m.sample_spacing_m > kMaxMissionSamples) {
    check.fail("mission.sample_spacing_m", format_double(m.sample_spacing_m),
               ">= " + format_double(m.path_length_m / kMaxMissionSamples) + " (at most " +
                   format_double(kMaxMissionSamples) + " samples)");
  }
}

// Paper Eq. (reward) and Eq. (UCB) of Section IV; the objective f with a_i >= 0 and
// sum a_i = 1 of Section V.
void check_learning(const LearningConfig& l, RangeCheck& check) {
  check.non_negative("learning.beta_v", l.beta_v);
  check.non_negative("learning.beta_d", l.beta_d);
  check.non_negative("learning.beta_h", l.beta_h);
  check.non_negative("learning.beta_p", l.beta_p);
  check.non_negative("learning.beta_hof", l.beta_hof);
  check.non_negative("learning.beta_pp", l.beta_pp);
  check.positive("learning.c", l.c);
  check.integer_at_least("learning.window_segments", l.window_segments, 1);
  check.open_closed("learning.discount", l.discount, 0.0, 1.0);
  bool weights_ok = true;
  for (std::size_t i = 0; i < l.objective_weights.size(); ++i) {
    weights_ok &= check.non_negative("learning.objective_weights[" + std::to_string(i) + "]",
                                     l.objective_weights[i]);
  }
  const double sum = std::accumulate(l.objective_weights.begin(), l.objective_weights.end(), 0.0);
  if (weights_ok && !(std::abs(sum - 1.0) <= kWeightSumTolerance)) {
    std::string value = "[";
    for (const double weight : l.objective_weights) {
      value += (value.size() > 1 ? ", " : "") + format_double(weight);
    }
    check.fail("learning.objective_weights", value + "] (sum " + format_double(sum) + ")",
               "weights summing to 1 within 1e-9");
  }
}

void check_radio_map(const RadioMapConfig& r, const NetworkConfig& n, RangeCheck& check) {
  const bool step_ok = check.open_closed("radio_map.step_m", r.step_m, 0.0, 1000.0);
  const bool area_ok = std::isfinite(n.area_m[0]) && std::isfinite(n.area_m[1]) &&
                       n.area_m[0] > 0.0 && n.area_m[1] > 0.0;
  if (r.enabled && step_ok && area_ok) {
    const double points = (n.area_m[0] / r.step_m + 1.0) * (n.area_m[1] / r.step_m + 1.0);
    if (points > kMaxRadioMapPoints) {
      const double min_step_m = std::sqrt(n.area_m[0] * n.area_m[1] / kMaxRadioMapPoints);
      check.fail("radio_map.step_m", format_double(r.step_m),
                 ">= about " + format_double(min_step_m) + " for this network.area_m (at most " +
                     format_double(kMaxRadioMapPoints) + " grid points per altitude)");
    }
  }
}

}  // namespace

FieldErrors validate_scenario(const Scenario& scenario) {
  FieldErrors errors;
  RangeCheck check(errors);
  check_network(scenario.network, check);
  check_antenna(scenario.antenna, check);
  check_channel(scenario.channel, check);
  check_link(scenario.link, scenario.network.prb_total, check);
  check_handover(scenario.link.handover, scenario, check);
  check_uav(scenario.uav, check);
  check_mission(scenario.mission, check);
  check_learning(scenario.learning, check);
  check_radio_map(scenario.radio_map, scenario.network, check);
  return errors;
}

}  // namespace skylink
