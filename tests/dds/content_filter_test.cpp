// A ContentFilteredTopic on link_kpi with "uav_id = %0" gives an agent only its own UAV's
// KPIs. (Needs the types' TypeObject: fastddsgen -typeobject.)
#include <gtest/gtest.h>

#include <map>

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

}  // namespace
}  // namespace skylink::dds
