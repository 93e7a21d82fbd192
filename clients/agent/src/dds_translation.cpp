#include "skylink/agent/dds_translation.hpp"

#include "skylink/dds/kpi_translation.hpp"
#include "skylink/dds/registration_translation.hpp"

namespace skylink::agent {

msg::SpeedCommand to_command(std::uint32_t uav_id, const SpeedChoice& choice) {
  return dds::make_speed_command(uav_id, choice.segment_index, choice.speed_mps);
}

msg::Registration make_registration(const AgentProfile& profile, std::uint32_t uav_id,
                                    std::uint64_t rd_seed, std::uint32_t batch_id) {
  dds::UavRegistration r;
  r.uav_id = uav_id;
  r.uav = profile.scenario.uav;
  r.mission = profile.scenario.mission;
  r.mission.seed = rd_seed;
  r.prb_uav = profile.scenario.link.prb_uav;
  r.target_rate_bps = profile.scenario.link.target_rate_bps;
  msg::Registration sample = dds::to_dds(r);
  sample.batch_id(batch_id);
  return sample;
}

}  // namespace skylink::agent
