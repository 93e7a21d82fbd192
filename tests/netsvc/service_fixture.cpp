#include "service_fixture.hpp"

#include <unistd.h>

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <string>

#include "skylink/dds/domain_id.hpp"
#include "skylink/dds/registration_translation.hpp"
#include "support/test_participant.hpp"

namespace skylink::netsvc::testing {

Scenario small_scenario() {
  Scenario s;
  // Two rings of sites at most: the hex layout over a 2 km x 2 km area.
  s.network.area_m = {2000.0, 2000.0};
  s.radio_map.enabled = false;  // the exact model: nothing to precompute
  s.uav.v_min_mps = 1.0;
  s.uav.v_max_mps = 20.0;
  s.uav.v_step_mps = 1.0;
  s.mission.path_length_m = 300.0;
  s.mission.segments = 6;
  s.mission.leg_length_m = 100.0;
  s.mission.sample_spacing_m = 2.0;
  return s;
}

msg::Registration registration_for(const Scenario& scenario, std::uint32_t uav_id,
                                   std::uint64_t seed) {
  dds::UavRegistration r;
  r.uav_id = uav_id;
  r.uav = scenario.uav;
  r.mission = scenario.mission;
  r.mission.seed = seed;
  r.prb_uav = scenario.link.prb_uav;
  r.target_rate_bps = scenario.link.target_rate_bps;
  return dds::to_dds(r);
}

NetsvcConfig test_config(const Scenario& scenario) {
  use_transports_in_process();  // before the service's participant
  NetsvcConfig config;
  config.scenario = scenario;
  ServiceConfig& s = config.service;
  s.domain_id = dds::domain_id_for_this_process();
  s.qos_file = dds::testing::qos_file_path();
  s.partition = dds::testing::test_participant_config("").partition;
  s.worker_threads = 2;
  s.max_uavs = 64;
  s.summary_period_s = 0.0;
  // Finished UAVs stay known for the whole test however slow the machine (a late command for
  // one is then `done`, never `unknown`); tests of disposal set a short linger.
  s.done_linger_s = 600.0;
  return config;
}

std::vector<msg::LinkKpi> fly_by_hand(TestAgent& agent, const msg::Registration& registration,
                                      std::uint32_t from_segment) {
  const std::uint32_t uav = registration.uav_id();
  std::vector<msg::LinkKpi> flown;
  const std::size_t before = agent.kpis(uav).size();
  double speed_mps = registration.v_min_mps();
  if (from_segment > 0) {
    const auto earlier = agent.kpis(uav);
    if (earlier.empty()) return flown;
    speed_mps = earlier.back().next_v_lo_mps();
  }
  for (std::uint32_t k = from_segment; k < registration.segments(); ++k) {
    agent.send_command(uav, k, speed_mps);
    const auto all = agent.wait_kpis(uav, before + flown.size() + 1, kWait);
    if (all.size() < before + flown.size() + 1) return flown;
    flown.push_back(all.back());
    speed_mps = all.back().next_v_lo_mps();
  }
  return flown;
}

dds::WriterQosEdit keep_all_commands() {
  return [](eprosima::fastdds::dds::DataWriterQos& qos) {
    qos.history().kind = eprosima::fastdds::dds::KEEP_ALL_HISTORY_QOS;
    qos.resource_limits().max_instances = 64;
    qos.resource_limits().max_samples_per_instance = 2'000;
    qos.resource_limits().max_samples = 64 * 2'000;
    qos.reliability().max_blocking_time = eprosima::fastrtps::Duration_t(10.0);
  };
}

dds::WriterQosEdit keep_commands(std::int32_t depth) {
  return [depth](eprosima::fastdds::dds::DataWriterQos& qos) {
    qos.durability().kind = eprosima::fastdds::dds::TRANSIENT_LOCAL_DURABILITY_QOS;
    qos.history().kind = eprosima::fastdds::dds::KEEP_LAST_HISTORY_QOS;
    qos.history().depth = depth;
    qos.resource_limits().max_samples_per_instance = depth;
    qos.resource_limits().max_samples = qos.resource_limits().max_instances * depth;
  };
}

std::unique_ptr<NetworkService> start_service(const NetsvcConfig& config) {
  auto service = std::make_unique<NetworkService>(config);
  service->configure();
  service->activate();
  return service;
}

}  // namespace skylink::netsvc::testing
