// The writer GUID in SampleInfo tells who wrote a sample: the basis of the rule that a UAV's
// commands and re-registrations must come from the agent that registered it.
#include "skylink/dds/writer_identity.hpp"

#include <fastdds/rtps/common/InstanceHandle.h>
#include <gtest/gtest.h>

#include "support/sample_factory.hpp"
#include "support/test_participant.hpp"
#include "support/test_reader.hpp"
#include "support/test_writer.hpp"

namespace skylink::dds {
namespace {

using eprosima::fastrtps::types::ReturnCode_t;
using testing::make_test_participant;
using testing::TestReader;
using testing::TestWriter;

TEST(WriterIdentity, SampleInfoNamesTheWriterAndItsParticipant) {
  auto service = make_test_participant("service");
  auto agent_a = make_test_participant("agent_a");
  auto agent_b = make_test_participant("agent_b");

  TestReader<msg::Registration> registrations(*service);
  registrations.init();
  TestReader<msg::SpeedCommand> commands(*service);
  commands.init();
  TestWriter<msg::Registration> registration_a(*agent_a);
  registration_a.init();
  TestWriter<msg::SpeedCommand> command_a(*agent_a);
  command_a.init();
  TestWriter<msg::SpeedCommand> command_b(*agent_b);  // a hostile agent steering UAV 1
  command_b.init();
  ASSERT_TRUE(registration_a.wait_discovery(1));
  ASSERT_TRUE(command_a.wait_discovery(1));
  ASSERT_TRUE(command_b.wait_discovery(1));

  ASSERT_EQ(registration_a.send(testing::make_registration(1)), ReturnCode_t::RETCODE_OK);
  const auto registration = registrations.block_for(1);
  ASSERT_EQ(registration.size(), 1U);
  const WriterGuid owner = writer_guid(registration[0].info);
  EXPECT_EQ(owner, registration_a.writer().guid());
  // publication_handle carries the same GUID.
  EXPECT_EQ(eprosima::fastrtps::rtps::iHandle2GUID(registration[0].info.publication_handle), owner);

  ASSERT_EQ(command_a.send(testing::make_command(1, 0)), ReturnCode_t::RETCODE_OK);
  const auto from_a = commands.block_for(1);
  ASSERT_EQ(from_a.size(), 1U);
  ASSERT_EQ(command_b.send(testing::make_command(1, 0)), ReturnCode_t::RETCODE_OK);
  const auto from_b = commands.block_for(1);
  ASSERT_EQ(from_b.size(), 1U);

  // A's command comes from another DataWriter than A's registration, but the same participant.
  EXPECT_FALSE(written_by(from_a[0].info, owner, OriginLevel::writer));
  EXPECT_TRUE(written_by(from_a[0].info, owner, OriginLevel::participant));
  EXPECT_EQ(writer_guid(from_a[0].info), command_a.writer().guid());
  // B shares neither.
  EXPECT_FALSE(written_by(from_b[0].info, owner, OriginLevel::writer));
  EXPECT_FALSE(written_by(from_b[0].info, owner, OriginLevel::participant));
  EXPECT_EQ(writer_guid(from_b[0].info), command_b.writer().guid());
  // A registration from the registering writer itself passes the strict rule.
  EXPECT_TRUE(written_by(registration[0].info, owner, OriginLevel::writer));
}

TEST(WriterIdentity, GuidComparisonsAndText) {
  WriterGuid a;
  a.guidPrefix.value[0] = 1;
  a.entityId.value[3] = 2;
  WriterGuid same_participant_other_writer = a;
  same_participant_other_writer.entityId.value[3] = 3;
  WriterGuid other = a;
  other.guidPrefix.value[11] = 9;
  EXPECT_TRUE(same_writer(a, a));
  EXPECT_FALSE(same_writer(a, same_participant_other_writer));
  EXPECT_TRUE(same_participant(a, same_participant_other_writer));
  EXPECT_FALSE(same_participant(a, other));
  EXPECT_NE(to_string(a), to_string(same_participant_other_writer));
  EXPECT_NE(to_string(a).find('|'), std::string::npos) << to_string(a);
}

}  // namespace
}  // namespace skylink::dds
