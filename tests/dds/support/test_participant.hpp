// Participants for in-process DDS tests: the domain comes from the process id and the
// partition names the process too, so test processes running in parallel never match.
#pragma once

#include <memory>
#include <string>

#include "skylink/dds/participant.hpp"

namespace skylink::dds::testing {

// The project's QoS file, deploy/config/skylink_qos.xml.
std::string qos_file_path();

// A participant on this process's test domain and partition with the project's QoS file.
ParticipantConfig test_participant_config(const std::string& name);
std::unique_ptr<Participant> make_test_participant(const std::string& name,
                                                   const QosOverrides& overrides = {});

}  // namespace skylink::dds::testing
