#include "skylink/agent/dds_translation.hpp"

#include "skylink/dds/kpi_translation.hpp"
#include "skylink/dds/registration_translation.hpp"

namespace skylink::agent {

static_assert(kReasonExpired == msg::REASON_EXPIRED);
static_assert(kReasonInternalError == msg::REASON_INTERNAL_ERROR);

ServiceStatus to_service_status(const msg::RegistrationStatus& sample) {
  ServiceStatus s;
  s.accepted = sample.accepted();
  s.reason_code = sample.reason_code();
  s.reason = sample.reason().to_string();
  s.segments = sample.segments();
  s.v_min_mps = sample.v_min_mps();
  s.v_max_mps = sample.v_max_mps();
  s.v_step_mps = sample.v_step_mps();
  return s;
}

SegmentKpi to_segment_kpi(const msg::LinkKpi& sample) {
  SegmentKpi k;
  k.segment_index = sample.segment_index();
  k.x_m = sample.x_m();
  k.y_m = sample.y_m();
  k.z_m = sample.z_m();
  k.serving_cell = sample.serving_cell();
  k.mean_sinr_dB = sample.mean_sinr_dB();
  k.mean_rate_bps = sample.mean_rate_bps();
  k.rho_d = sample.rho_d();
  k.ho_count_segment = sample.ho_count_segment();
  k.ho_count_total = sample.ho_count_total();
  k.mean_power_W = sample.mean_power_W();
  k.energy_J = sample.energy_J();
  k.duration_s = sample.duration_s();
  k.distance_m = sample.distance_m();
  k.next_v_lo_mps = sample.next_v_lo_mps();
  k.next_v_hi_mps = sample.next_v_hi_mps();
  k.done = sample.done();
  return k;
}

msg::SpeedCommand to_command(std::uint32_t uav_id, const SpeedChoice& choice) {
  return dds::make_speed_command(uav_id, choice.segment_index, choice.speed_mps);
}

msg::Registration make_registration(const AgentProfile& profile, std::uint32_t uav_id,
                                    std::uint64_t rd_seed) {
  dds::UavRegistration r;
  r.uav_id = uav_id;
  r.uav = profile.scenario.uav;
  r.mission = profile.scenario.mission;
  r.mission.seed = rd_seed;
  r.prb_uav = profile.scenario.link.prb_uav;
  r.target_rate_bps = profile.scenario.link.target_rate_bps;
  return dds::to_dds(r);
}

}  // namespace skylink::agent
