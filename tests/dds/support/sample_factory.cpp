#include "support/sample_factory.hpp"

namespace skylink::dds::testing {

msg::Registration make_registration(std::uint32_t uav_id) {
  msg::Registration r;
  r.uav_id(uav_id);
  r.altitude_m(120.5);
  r.v_min_mps(2.0);
  r.v_max_mps(24.0);
  r.v_step_mps(0.5);
  r.a_max_mps2(4.25);
  r.rd_seed(0x1234'5678'9abc'def0ULL + uav_id);  // uses all 64 bits
  r.path_length_m(8'000.0);
  r.segments(160);
  r.leg_length_m(750.0);
  r.boundary(msg::BOUNDARY_REDRAW);
  r.sample_spacing_m(2.5);
  for (int i = 0; i < 3; ++i) {
    msg::Waypoint w;
    w.x_m(-100.0 + 10.0 * i);
    w.y_m(50.0 - 5.0 * i);
    r.waypoints().push_back(w);
  }
  r.prb_uav(3);
  r.target_rate_bps(250'000.0);
  return r;
}

msg::RegistrationStatus make_status(std::uint32_t uav_id) {
  msg::RegistrationStatus s;
  s.uav_id(uav_id);
  s.accepted(false);
  s.reason_code(msg::REASON_INVALID_FIELD);
  s.reason("uav.altitude_m = 400 (allowed (22.5, 300])");
  s.segments(160);
  s.v_min_mps(2.0);
  s.v_max_mps(24.0);
  s.v_step_mps(0.5);
  return s;
}

msg::LinkKpi make_kpi(std::uint32_t uav_id, std::uint32_t segment_index) {
  msg::LinkKpi k;
  k.uav_id(uav_id);
  k.segment_index(segment_index);
  k.x_m(-1234.5);
  k.y_m(987.25);
  k.z_m(150.0);
  k.serving_cell(42);
  k.mean_sinr_dB(-3.75);
  k.mean_rate_bps(321'000.5);
  k.rho_d(0.125);
  k.ho_count_segment(2);
  k.ho_count_total(17);
  k.ho_failures_segment(3);
  k.rlf_count_segment(5);
  k.ping_pongs_segment(7);
  k.interruption_s(0.625);
  k.mean_power_W(160.5);
  k.energy_J(8025.0);
  k.duration_s(50.0);
  k.distance_m(1000.0);
  k.next_v_lo_mps(15.0);
  k.next_v_hi_mps(25.0);
  k.done(true);
  return k;
}

msg::SpeedCommand make_command(std::uint32_t uav_id, std::uint32_t segment_index) {
  msg::SpeedCommand c;
  c.uav_id(uav_id);
  c.segment_index(segment_index);
  c.speed_mps(17.5);
  return c;
}

}  // namespace skylink::dds::testing
