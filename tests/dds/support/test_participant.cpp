#include "support/test_participant.hpp"

#include <unistd.h>

#include "skylink/dds/domain_id.hpp"

namespace skylink::dds::testing {

std::string qos_file_path() {
  return std::string(SKYLINK_SOURCE_DIR) + "/deploy/config/skylink_qos.xml";
}

ParticipantConfig test_participant_config(const std::string& name) {
  ParticipantConfig config;
  config.domain_id = domain_id_for_this_process();
  config.qos_file = qos_file_path();
  config.name = name;
  config.partition = "skylink_test_" + std::to_string(::getpid());
  return config;
}

std::unique_ptr<Participant> make_test_participant(const std::string& name,
                                                   const QosOverrides& overrides) {
  ParticipantConfig config = test_participant_config(name);
  config.overrides = overrides;
  return std::make_unique<Participant>(config);
}

}  // namespace skylink::dds::testing
