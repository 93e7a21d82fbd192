#include "skylink/monitor/endpoint_census.hpp"

#include <gtest/gtest.h>

#include "monitor_samples.hpp"

namespace skylink::monitor {
namespace {

dds::EndpointEvent endpoint(const dds::WriterGuid& guid, const std::string& topic, bool writer,
                            std::vector<std::string> partitions = {}) {
  dds::EndpointEvent e;
  e.guid = guid;
  e.topic_name = topic;
  e.type_name = "skylink::msg::T";
  e.partitions = std::move(partitions);
  e.writer = writer;
  return e;
}

const TopicCensus& find(const std::vector<TopicCensus>& topics, const std::string& name) {
  for (const TopicCensus& t : topics) {
    if (t.topic == name) return t;
  }
  throw std::runtime_error("no topic " + name);
}

TEST(EndpointCensus, CountsWritersAndReadersPerTopicAndForgetsRemovedOnes) {
  EndpointCensus census("");
  census.on_endpoint(endpoint(testing::guid(1, 1), "skylink/link_kpi", true));
  census.on_endpoint(endpoint(testing::guid(2, 1), "skylink/link_kpi", false));
  census.on_endpoint(endpoint(testing::guid(3, 1), "skylink/link_kpi", false));
  dds::EndpointEvent gone = endpoint(testing::guid(3, 1), "skylink/link_kpi", false);
  gone.present = false;
  census.on_endpoint(gone);
  const std::vector<TopicCensus> topics = census.topics();
  ASSERT_EQ(topics.size(), 6U);  // every Skylink topic, even without endpoints
  EXPECT_EQ(topics[0].topic, "skylink/registration");
  const TopicCensus& kpi = find(topics, "skylink/link_kpi");
  EXPECT_EQ(kpi.writers, 1U);
  EXPECT_EQ(kpi.readers, 1U);
  EXPECT_EQ(kpi.type, "skylink::msg::T");
  EXPECT_EQ(find(topics, "skylink/registration").writers, 0U);
}

TEST(EndpointCensus, OnlyTheMonitorsPartitionCounts) {
  EndpointCensus census("fleet-a");
  census.on_endpoint(endpoint(testing::guid(1, 1), "skylink/link_kpi", true, {"fleet-a"}));
  census.on_endpoint(endpoint(testing::guid(2, 1), "skylink/link_kpi", true, {"fleet-b"}));
  census.on_endpoint(endpoint(testing::guid(3, 1), "skylink/link_kpi", true));
  EXPECT_EQ(find(census.topics(), "skylink/link_kpi").writers, 1U);

  EndpointCensus plain("");
  plain.on_endpoint(endpoint(testing::guid(1, 1), "skylink/link_kpi", true, {"fleet-a"}));
  plain.on_endpoint(endpoint(testing::guid(3, 1), "skylink/link_kpi", true));
  EXPECT_EQ(find(plain.topics(), "skylink/link_kpi").writers, 1U);
}

TEST(EndpointCensus, LeavesOutItsOwnEndpointsAndOtherApplications) {
  EndpointCensus census("");
  census.set_own_prefix(testing::guid(4, 1).guidPrefix);
  census.on_endpoint(endpoint(testing::guid(4, 1), "skylink/link_kpi", false));
  census.on_endpoint(endpoint(testing::guid(5, 1), "rt/chatter", true));
  census.on_endpoint(endpoint(testing::guid(6, 1), "skylink/future_topic", true));
  const std::vector<TopicCensus> topics = census.topics();
  EXPECT_EQ(find(topics, "skylink/link_kpi").readers, 0U);
  ASSERT_EQ(topics.size(), 7U);
  EXPECT_EQ(topics.back().topic, "skylink/future_topic");
  EXPECT_EQ(topics.back().writers, 1U);
}

}  // namespace
}  // namespace skylink::monitor
