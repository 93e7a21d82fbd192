// The Participant wrapper: topics, entity bookkeeping, and errors that say what failed.
#include "skylink/dds/participant.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "skylink/dds/domain_id.hpp"
#include "skylink/dds/topic_traits.hpp"
#include "support/test_participant.hpp"

namespace skylink::dds {
namespace {

using testing::make_test_participant;

std::string error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(Topics, AllNamesShareThePrefix) {
  for (const TopicId id : kAllTopics) {
    EXPECT_EQ(std::string_view(topic_name(id)).substr(0, kTopicPrefix.size()), kTopicPrefix);
  }
  EXPECT_STREQ(topic_name(TopicId::registration), "skylink/registration");
  EXPECT_STREQ(topic_name(TopicId::registration_status), "skylink/registration_status");
  EXPECT_STREQ(topic_name(TopicId::link_kpi), "skylink/link_kpi");
  EXPECT_STREQ(topic_name(TopicId::speed_command), "skylink/speed_command");
  EXPECT_EQ(topic_short_name(TopicId::link_kpi), "link_kpi");
}

TEST(ParticipantTest, CreatesTheFourTopicsWithTheirTypes) {
  auto participant = make_test_participant("topics");
  EXPECT_EQ(participant->topic(TopicId::registration).get_name(), "skylink/registration");
  EXPECT_EQ(participant->topic(TopicId::registration).get_type_name(),
            "skylink::msg::Registration");
  EXPECT_EQ(participant->topic(TopicId::registration_status).get_type_name(),
            "skylink::msg::RegistrationStatus");
  EXPECT_EQ(participant->topic(TopicId::link_kpi).get_type_name(), "skylink::msg::LinkKpi");
  EXPECT_EQ(participant->topic(TopicId::speed_command).get_type_name(),
            "skylink::msg::SpeedCommand");
  EXPECT_EQ(participant->domain_participant().get_domain_id(),
            static_cast<eprosima::fastdds::dds::DomainId_t>(domain_id_for_this_process()));
}

TEST(ParticipantTest, PartitionIsAppliedToPublisherAndSubscriber) {
  auto participant = make_test_participant("partition");
  const std::string expected = participant->config().partition;
  ASSERT_FALSE(expected.empty());
  const auto publisher_qos = participant->publisher().get_qos();
  ASSERT_EQ(publisher_qos.partition().size(), 1U);
  EXPECT_EQ(publisher_qos.partition().names()[0], expected);
  const auto subscriber_qos = participant->subscriber().get_qos();
  ASSERT_EQ(subscriber_qos.partition().size(), 1U);
  EXPECT_EQ(subscriber_qos.partition().names()[0], expected);
}

TEST(ParticipantTest, MissingQosFileFailsTheConstructorWithTheFileName) {
  ParticipantConfig config = testing::test_participant_config("bad_file");
  config.qos_file = "missing/qos.xml";
  const std::string error = error_of([&] { Participant participant(config); });
  EXPECT_NE(error.find("missing/qos.xml"), std::string::npos) << error;
}

TEST(ParticipantTest, InvalidFilterExpressionIsAnErrorWithTheExpression) {
  auto participant = make_test_participant("filter");
  const std::string error = error_of([&] {
    participant->create_filtered_topic(TopicId::link_kpi, "bad_filter", "no_such_field = %0",
                                       {"1"});
  });
  EXPECT_NE(error.find("no_such_field = %0"), std::string::npos) << error;
}

TEST(ParticipantTest, FilteredTopicOverAnotherTopicIsRefused) {
  auto participant = make_test_participant("filter");
  auto& filtered =
      participant->create_filtered_topic(TopicId::link_kpi, "kpi_of_1", "uav_id = %0", {"1"});
  ReaderOptions options;
  options.filtered_topic = &filtered;
  EXPECT_THROW(participant->create_reader(TopicId::speed_command, options), std::invalid_argument);
  EXPECT_NO_THROW(participant->create_reader(TopicId::link_kpi, options));
}

TEST(ParticipantTest, EntitiesCanBeDeletedEarlyButOnlyByTheirParticipant) {
  auto a = make_test_participant("a");
  auto b = make_test_participant("b");
  auto& writer = a->create_writer(TopicId::speed_command);
  auto& reader = a->create_reader(TopicId::link_kpi);
  EXPECT_THROW(b->delete_writer(writer), std::invalid_argument);
  EXPECT_THROW(b->delete_reader(reader), std::invalid_argument);
  EXPECT_NO_THROW(a->delete_writer(writer));
  EXPECT_NO_THROW(a->delete_reader(reader));
  auto& filtered = a->create_filtered_topic(TopicId::link_kpi, "kpi_of_2", "uav_id = %0", {"2"});
  EXPECT_NO_THROW(a->delete_filtered_topic(filtered));
}

TEST(ParticipantTest, DestructorDeletesAReaderBeforeItsFilteredTopic) {
  // Fast DDS refuses to delete a ContentFilteredTopic that a reader still uses; the wrapper's
  // order (readers first) makes the teardown succeed. Recreating the same name proves the
  // first filtered topic is gone.
  for (int round = 0; round < 2; ++round) {
    auto participant = make_test_participant("teardown");
    auto& filtered =
        participant->create_filtered_topic(TopicId::link_kpi, "kpi_of_3", "uav_id = %0", {"3"});
    ReaderOptions options;
    options.filtered_topic = &filtered;
    participant->create_reader(TopicId::link_kpi, options);
    participant->create_writer(TopicId::link_kpi);
  }
}

TEST(DomainId, DerivedFromThePidInTheValidRange) {
  // 1 + pid % 200
  EXPECT_EQ(domain_id_for_pid(0), 1U);
  EXPECT_EQ(domain_id_for_pid(199), 200U);
  EXPECT_EQ(domain_id_for_pid(200), 1U);
  EXPECT_EQ(domain_id_for_pid(12'345), 146U);  // 12345 = 61 * 200 + 145
  const std::uint32_t mine = domain_id_for_this_process();
  EXPECT_GE(mine, 1U);
  EXPECT_LE(mine, 200U);
}

}  // namespace
}  // namespace skylink::dds
