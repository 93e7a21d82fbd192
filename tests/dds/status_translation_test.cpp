// RegistrationStatus built in one place: accepted with the mission's echo, rejected with the
// reason code and the reason cut to the IDL bound with a visible "...".
#include "skylink/dds/status_translation.hpp"

#include <gtest/gtest.h>

#include <string>

namespace skylink::dds {
namespace {

TEST(StatusTranslation, AcceptedEchoesTheMission) {
  const msg::RegistrationStatus status = accepted_status(17, MissionEcho{40, 1.0, 20.0, 0.5});
  EXPECT_EQ(status.uav_id(), 17u);
  EXPECT_TRUE(status.accepted());
  EXPECT_EQ(status.reason_code(), msg::REASON_OK);
  EXPECT_EQ(status.reason().to_string(), "");
  EXPECT_EQ(status.segments(), 40u);
  EXPECT_EQ(status.v_min_mps(), 1.0);
  EXPECT_EQ(status.v_max_mps(), 20.0);
  EXPECT_EQ(status.v_step_mps(), 0.5);
}

TEST(StatusTranslation, RejectedCarriesCodeAndReason) {
  const msg::RegistrationStatus status =
      rejected_status(3, msg::REASON_CAPACITY, "the service flies its maximum");
  EXPECT_EQ(status.uav_id(), 3u);
  EXPECT_FALSE(status.accepted());
  EXPECT_EQ(status.reason_code(), msg::REASON_CAPACITY);
  EXPECT_EQ(status.reason().to_string(), "the service flies its maximum");
  EXPECT_EQ(status.segments(), 0u);
  EXPECT_EQ(status.v_min_mps(), 0.0);
}

TEST(StatusTranslation, ALongReasonIsCutVisibly) {
  const std::string exact(msg::MAX_REASON_LENGTH, 'x');
  EXPECT_EQ(rejected_status(1, msg::REASON_INVALID_FIELD, exact).reason().to_string(), exact);
  const std::string text =
      rejected_status(1, msg::REASON_INVALID_FIELD, exact + "y").reason().to_string();
  EXPECT_EQ(text.size(), msg::MAX_REASON_LENGTH);
  EXPECT_EQ(text, std::string(msg::MAX_REASON_LENGTH - 3, 'x') + "...");
}

}  // namespace
}  // namespace skylink::dds
