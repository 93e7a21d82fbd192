// Each Skylink type goes through a writer/reader pair unchanged, and the generated type
// support has the properties the design relies on (keys, plain hot-path types, bounds).
#include <gtest/gtest.h>

#include <string>

#include "skylink/dds/topic_traits.hpp"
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

template <class T>
class TypeRoundTrip : public ::testing::Test {};

using SkylinkTypes =
    ::testing::Types<msg::Registration, msg::RegistrationStatus, msg::LinkKpi, msg::SpeedCommand>;
TYPED_TEST_SUITE(TypeRoundTrip, SkylinkTypes);

TYPED_TEST(TypeRoundTrip, SampleArrivesUnchangedFromTheWriter) {
  auto sending = make_test_participant("types_writer");
  auto receiving = make_test_participant("types_reader");
  TestReader<TypeParam> reader(*receiving);
  reader.init();
  TestWriter<TypeParam> writer(*sending);
  writer.init();
  ASSERT_TRUE(writer.wait_discovery(1));

  const TypeParam sent = testing::make_sample<TypeParam>(17);
  ASSERT_EQ(writer.send(sent), ReturnCode_t::RETCODE_OK);

  const auto received = reader.block_for(1);
  ASSERT_EQ(received.size(), 1U);
  EXPECT_TRUE(received[0].data == sent);  // generated operator==: every field
  EXPECT_EQ(received[0].info.sample_identity.writer_guid(), writer.writer().guid());
}

TYPED_TEST(TypeRoundTrip, KeyIsTheUavIdAlone) {
  typename TopicTraits<TypeParam>::PubSubType type;
  ASSERT_TRUE(type.m_isGetKeyDefined);
  TypeParam a = testing::make_sample<TypeParam>(5);
  TypeParam b = testing::make_sample<TypeParam>(5);
  TypeParam c = testing::make_sample<TypeParam>(6);
  b.uav_id(5);
  eprosima::fastrtps::rtps::InstanceHandle_t ha;
  eprosima::fastrtps::rtps::InstanceHandle_t hb;
  eprosima::fastrtps::rtps::InstanceHandle_t hc;
  ASSERT_TRUE(type.getKey(&a, &ha));
  ASSERT_TRUE(type.getKey(&b, &hb));
  ASSERT_TRUE(type.getKey(&c, &hc));
  EXPECT_EQ(ha, hb);
  EXPECT_NE(ha, hc);
}

TEST(TypeSupport, NamesAreFullyQualified) {
  EXPECT_EQ(msg::RegistrationPubSubType().getName(), std::string("skylink::msg::Registration"));
  EXPECT_EQ(msg::RegistrationStatusPubSubType().getName(),
            std::string("skylink::msg::RegistrationStatus"));
  EXPECT_EQ(msg::LinkKpiPubSubType().getName(), std::string("skylink::msg::LinkKpi"));
  EXPECT_EQ(msg::SpeedCommandPubSubType().getName(), std::string("skylink::msg::SpeedCommand"));
}

TEST(TypeSupport, HotPathTypesArePlainAndEveryTypeIsBounded) {
  EXPECT_TRUE(msg::LinkKpiPubSubType().is_plain());
  EXPECT_TRUE(msg::SpeedCommandPubSubType().is_plain());
  EXPECT_FALSE(msg::RegistrationPubSubType().is_plain());  // it holds a sequence
  EXPECT_TRUE(msg::RegistrationPubSubType().is_bounded());
  EXPECT_TRUE(msg::RegistrationStatusPubSubType().is_bounded());
  EXPECT_TRUE(msg::LinkKpiPubSubType().is_bounded());
  EXPECT_TRUE(msg::SpeedCommandPubSubType().is_bounded());
}

TEST(TypeSupport, KpiSizesAreTheDocumentedOnes) {
  // The sizes batch.idl and docs/dds.md give: a LinkKpi of 145 bytes, 152 per entry of a
  // sequence (its doubles realigned), a full LinkKpiBatch of 38,929 bytes, inside one UDP
  // datagram with room for the RTPS headers.
  EXPECT_EQ(msg::LinkKpi::getMaxCdrSerializedSize(0), 145u);
  msg::LinkKpiBatch one;
  one.kpis().resize(1);
  msg::LinkKpiBatch full;
  full.kpis().resize(msg::MAX_BATCH_UAVS);
  const std::size_t full_size = msg::LinkKpiBatch::getCdrSerializedSize(full, 0);
  EXPECT_EQ(full_size, msg::LinkKpiBatch::getMaxCdrSerializedSize(0));
  EXPECT_EQ(full_size - msg::LinkKpiBatch::getCdrSerializedSize(one, 0),
            (msg::MAX_BATCH_UAVS - 1) * 152u);
  EXPECT_EQ(full_size, 38'929u);
  EXPECT_LT(full_size, 60'000u);
}

TEST(TypeSupport, ReasonLongerThanItsBoundIsCut) {
  // string<256> is generated as fastrtps::fixed_string<256>, which truncates on assignment.
  msg::RegistrationStatus status;
  status.reason(std::string(300, 'x'));
  EXPECT_EQ(status.reason().size(), msg::MAX_REASON_LENGTH);
}

TEST(TypeSupport, RegistrationWithTheMaximumWaypointsRoundTrips) {
  auto sending = make_test_participant("waypoints_writer");
  auto receiving = make_test_participant("waypoints_reader");
  TestReader<msg::Registration> reader(*receiving);
  reader.init();
  TestWriter<msg::Registration> writer(*sending);
  writer.init();
  ASSERT_TRUE(writer.wait_discovery(1));

  msg::Registration sent = testing::make_registration(3);
  sent.waypoints().resize(msg::MAX_WAYPOINTS);
  for (std::size_t i = 0; i < sent.waypoints().size(); ++i) {
    sent.waypoints()[i].x_m(static_cast<double>(i));
    sent.waypoints()[i].y_m(-static_cast<double>(i));
  }
  ASSERT_EQ(writer.send(sent), ReturnCode_t::RETCODE_OK);
  const auto received = reader.block_for(1);
  ASSERT_EQ(received.size(), 1U);
  EXPECT_TRUE(received[0].data == sent);
}

// Surprise of Fast DDS 2.9 / fastddsgen 2.3: sequence bounds are not enforced. A registration
// with one waypoint too many is written and delivered (its payload is sized to the data, with
// the DYNAMIC_REUSABLE memory policy of the profile). The service must check the bound itself;
// to_core does (registration_translation_test).
TEST(TypeSupport, WaypointBoundIsNotEnforcedByDds) {
  auto sending = make_test_participant("waypoints_writer");
  auto receiving = make_test_participant("waypoints_reader");
  TestReader<msg::Registration> reader(*receiving);
  reader.init();
  TestWriter<msg::Registration> writer(*sending);
  writer.init();
  ASSERT_TRUE(writer.wait_discovery(1));

  msg::Registration sent = testing::make_registration(4);
  sent.waypoints().resize(msg::MAX_WAYPOINTS + 1);
  ASSERT_EQ(writer.send(sent), ReturnCode_t::RETCODE_OK);
  const auto received = reader.block_for(1);
  ASSERT_EQ(received.size(), 1U);
  EXPECT_EQ(received[0].data.waypoints().size(), msg::MAX_WAYPOINTS + 1);
}

}  // namespace
}  // namespace skylink::dds
