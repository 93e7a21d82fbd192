// RegistrationStatus built in one place: accepted with the mission's echo, rejected with the
// reason code and the reason cut to the IDL bound with a visible "...".
#include "skylink/dds/status_translation.hpp"

#include <gtest/gtest.h>

#include <string>

namespace skylink::dds {
namespace {

WriterGuid some_writer() {
  GuidOctets octets{};
  for (std::size_t i = 0; i < octets.size(); ++i) octets[i] = static_cast<std::uint8_t>(i + 1);
  return from_octets(octets);
}

TEST(StatusTranslation, AcceptedEchoesTheMission) {
  const msg::RegistrationStatus status =
      accepted_status(StatusKey{17, some_writer()}, MissionEcho{40, 1.0, 20.0, 0.5});
  EXPECT_EQ(status.uav_id(), 17u);
  EXPECT_EQ(registration_writer_of(status), some_writer());
  EXPECT_TRUE(status.accepted());
  EXPECT_EQ(status.reason_code(), msg::REASON_OK);
  EXPECT_EQ(status.reason().to_string(), "");
  EXPECT_EQ(status.segments(), 40u);
  EXPECT_EQ(status.v_min_mps(), 1.0);
  EXPECT_EQ(status.v_max_mps(), 20.0);
  EXPECT_EQ(status.v_step_mps(), 0.5);
}

TEST(StatusTranslation, RejectedCarriesCodeAndReason) {
  const msg::RegistrationStatus status = rejected_status(
      StatusKey{3, some_writer()}, msg::REASON_CAPACITY, "the service flies its maximum");
  EXPECT_EQ(status.uav_id(), 3u);
  EXPECT_EQ(registration_writer_of(status), some_writer());
  EXPECT_FALSE(status.accepted());
  EXPECT_EQ(status.reason_code(), msg::REASON_CAPACITY);
  EXPECT_EQ(status.reason().to_string(), "the service flies its maximum");
  EXPECT_EQ(status.segments(), 0u);
  EXPECT_EQ(status.v_min_mps(), 0.0);
}

TEST(StatusTranslation, ALongReasonIsCutVisibly) {
  const std::string exact(msg::MAX_REASON_LENGTH, 'x');
  EXPECT_EQ(rejected_status(StatusKey{1, some_writer()}, msg::REASON_INVALID_FIELD, exact)
                .reason()
                .to_string(),
            exact);
  const std::string text =
      rejected_status(StatusKey{1, some_writer()}, msg::REASON_INVALID_FIELD, exact + "y")
          .reason()
          .to_string();
  EXPECT_EQ(text.size(), msg::MAX_REASON_LENGTH);
  EXPECT_EQ(text, std::string(msg::MAX_REASON_LENGTH - 3, 'x') + "...");
}

// The 16 octets are the GUID as RTPS sends it: the prefix first, then the entity id.
TEST(StatusTranslation, TheRegistrationWriterKeyIsTheWireGuid) {
  const WriterGuid guid = some_writer();
  const GuidOctets octets = to_octets(guid);
  EXPECT_EQ(octets[0], guid.guidPrefix.value[0]);
  EXPECT_EQ(octets[11], guid.guidPrefix.value[11]);
  EXPECT_EQ(octets[12], guid.entityId.value[0]);
  EXPECT_EQ(octets[15], guid.entityId.value[3]);
  EXPECT_EQ(from_octets(octets), guid);
  EXPECT_EQ(status_key_sample(StatusKey{9, guid}).registration_writer(), octets);
}

// The hello names the writer it answers and no UAV; an answer is never taken for one.
TEST(StatusTranslation, TheHelloIsKeyedByTheReservedIdAndTheWriter) {
  const msg::RegistrationStatus hello = writer_heard_status(some_writer());
  EXPECT_EQ(hello.uav_id(), 4294967295u);
  EXPECT_EQ(registration_writer_of(hello), some_writer());
  EXPECT_FALSE(hello.accepted());
  EXPECT_EQ(hello.reason_code(), msg::REASON_WRITER_HEARD);
  EXPECT_EQ(hello.segments(), 0u);
  EXPECT_TRUE(is_writer_heard(hello));
  EXPECT_FALSE(is_writer_heard(accepted_status(StatusKey{17, some_writer()}, MissionEcho{})));
  EXPECT_FALSE(is_writer_heard(
      rejected_status(StatusKey{4294967294u, some_writer()}, msg::REASON_CAPACITY, "full")));
}

}  // namespace
}  // namespace skylink::dds
