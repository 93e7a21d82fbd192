// Without a QoS file a participant uses the copy of skylink_qos.xml compiled into the library.
// This executable never loads the file first, so the embedded copy is what it sees.
#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>

#include "skylink/dds/participant.hpp"
#include "support/test_participant.hpp"

namespace skylink::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;

bool profiles_file_from_environment() {
  return std::getenv("FASTRTPS_DEFAULT_PROFILES_FILE") != nullptr;
}

TEST(EmbeddedQos, ParticipantWithoutAFileUsesTheEmbeddedProfiles) {
  ParticipantConfig config = testing::test_participant_config("embedded");
  config.qos_file.clear();
  Participant participant(config);
  const auto& qos = participant.create_writer(TopicId::link_kpi).get_qos();
  EXPECT_EQ(qos.resource_limits().max_instances, 10'000);
  EXPECT_EQ(qos.history().depth, 4);  // Fast DDS's default is 1
  EXPECT_EQ(participant.domain_participant().get_qos().name().to_string(), "embedded");
}

TEST(EmbeddedQos, AFileAfterTheEmbeddedCopyIsRefused) {
  if (profiles_file_from_environment()) {
    GTEST_SKIP() << "FASTRTPS_DEFAULT_PROFILES_FILE is set: the embedded copy is not used";
  }
  load_qos_profiles("");
  EXPECT_THROW(load_qos_profiles(testing::qos_file_path()), std::runtime_error);
}

}  // namespace
}  // namespace skylink::dds
