// A ContentFilteredTopic on link_kpi gives an agent only its own UAVs' KPIs: with the DDS-SQL
// filter "uav_id = %0" (needs the types' TypeObject: fastddsgen -typeobject) and with the
// Skylink uav_id filter class (uav_id_filter.hpp) over id ranges.
#include <gtest/gtest.h>

#include <map>

#include "skylink/dds/uav_id_filter.hpp"
#include "support/sample_factory.hpp"
#include "support/test_participant.hpp"
#include "support/test_reader.hpp"
#include "support/test_writer.hpp"

namespace skylink::dds {
namespace {

using eprosima::fastrtps::types::ReturnCode_t;
using testing::make_kpi;
using testing::make_test_participant;
using testing::TestReader;
using testing::TestWriter;

constexpr std::uint32_t kUavs = 10;
constexpr std::uint32_t kSegments = 3;

TEST(ContentFilter, EachFilteredReaderGetsOnlyItsUav) {
  auto service = make_test_participant("service");
  auto agent = make_test_participant("agent");  // one agent process hosting UAVs 3 and 5

  auto& kpi_of_3 = agent->create_filtered_topic(TopicId::link_kpi, "skylink/link_kpi/uav_3",
                                                "uav_id = %0", {"3"});
  auto& kpi_of_5 = agent->create_filtered_topic(TopicId::link_kpi, "skylink/link_kpi/uav_5",
                                                "uav_id = %0", {"5"});
  TestReader<msg::LinkKpi> reader_3(*agent);
  reader_3.filter(kpi_of_3).init();
  TestReader<msg::LinkKpi> reader_5(*agent);
  reader_5.filter(kpi_of_5).init();
  TestReader<msg::LinkKpi> everything(*agent);  // unfiltered: proves the others were sent
  everything.init();

  TestWriter<msg::LinkKpi> writer(*service);
  writer.init();
  ASSERT_TRUE(writer.wait_discovery(3));
  // Both sides matched: a VOLATILE reader that matches the writer only after the first
  // samples went out does not get them.
  for (auto* reader : {&reader_3, &reader_5, &everything}) ASSERT_TRUE(reader->wait_discovery(1));

  // The filtered UAVs go last. Delivery from one reliable writer is in order, so a reader
  // whose filter let other UAVs through would see those first and fail below.
  const auto send_uav = [&](std::uint32_t uav) {
    for (std::uint32_t segment = 0; segment < kSegments; ++segment) {
      ASSERT_EQ(writer.send(make_kpi(uav, segment)), ReturnCode_t::RETCODE_OK);
    }
  };
  for (std::uint32_t uav = 0; uav < kUavs; ++uav) {
    if (uav != 3 && uav != 5) {
      send_uav(uav);
    }
  }
  send_uav(3);
  send_uav(5);

  EXPECT_EQ(everything.block_for(kUavs * kSegments).size(), kUavs * kSegments);
  for (auto [reader, uav] : {std::pair{&reader_3, 3U}, std::pair{&reader_5, 5U}}) {
    SCOPED_TRACE(uav);
    const auto received = reader->block_for(kSegments);
    ASSERT_EQ(received.size(), kSegments);
    for (std::uint32_t i = 0; i < kSegments; ++i) {
      EXPECT_EQ(received[i].data.uav_id(), uav);
      EXPECT_EQ(received[i].data.segment_index(), i);
    }
  }
}

TEST(ContentFilter, TheUavIdClassPassesExactlyItsRanges) {
  auto service = make_test_participant("service");
  auto agent = make_test_participant("agent");  // hosts UAVs 2-4 and 8
  auto& mine =
      agent->create_filtered_topic(TopicId::link_kpi, "skylink/link_kpi/agent",
                                   kUavIdFilterExpression, {"2-4", "8"}, kUavIdFilterClass);
  TestReader<msg::LinkKpi> filtered(*agent);
  filtered.filter(mine).init();
  TestReader<msg::LinkKpi> everything(*agent);
  everything.init();
  TestWriter<msg::LinkKpi> writer(*service);
  writer.init();
  ASSERT_TRUE(writer.wait_discovery(2));
  ASSERT_TRUE(filtered.wait_discovery(1));
  ASSERT_TRUE(everything.wait_discovery(1));

  for (std::uint32_t uav = 0; uav < kUavs; ++uav) {
    ASSERT_EQ(writer.send(make_kpi(uav, 0)), ReturnCode_t::RETCODE_OK);
  }
  EXPECT_EQ(everything.block_for(kUavs).size(), kUavs);
  // Four KPIs pass; in order from one reliable writer, so a fifth would come before the last.
  const auto received = filtered.block_for(4);
  ASSERT_EQ(received.size(), 4U);
  std::vector<std::uint32_t> ids;
  for (const auto& r : received) ids.push_back(r.data.uav_id());
  EXPECT_EQ(ids, (std::vector<std::uint32_t>{2, 3, 4, 8}));
  ASSERT_EQ(writer.send(make_kpi(9, 1)), ReturnCode_t::RETCODE_OK);
  ASSERT_EQ(writer.send(make_kpi(8, 1)), ReturnCode_t::RETCODE_OK);
  // block_for takes the samples that came since the last call: UAV 9's would come first.
  const auto next = filtered.block_for(1);
  ASSERT_EQ(next.size(), 1U);
  EXPECT_EQ(next[0].data.uav_id(), 8U);
  EXPECT_EQ(next[0].data.segment_index(), 1U);
}

TEST(ContentFilter, TheUavIdClassRefusesBadParametersAndOtherExpressions) {
  auto agent = make_test_participant("agent");
  EXPECT_THROW(agent->create_filtered_topic(TopicId::link_kpi, "bad_range", kUavIdFilterExpression,
                                            {"9-2"}, kUavIdFilterClass),
               std::runtime_error);
  EXPECT_THROW(agent->create_filtered_topic(TopicId::link_kpi, "bad_id", kUavIdFilterExpression,
                                            {"x"}, kUavIdFilterClass),
               std::runtime_error);
  EXPECT_THROW(agent->create_filtered_topic(TopicId::link_kpi, "bad_expression", "uav_id = %0",
                                            {"1"}, kUavIdFilterClass),
               std::runtime_error);
  EXPECT_THROW(agent->create_filtered_topic(TopicId::link_kpi, "no_range", kUavIdFilterExpression,
                                            {}, kUavIdFilterClass),
               std::runtime_error);
}

}  // namespace
}  // namespace skylink::dds
