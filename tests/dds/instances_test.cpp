// The fleet-size trap: Fast DDS keyed endpoints accept 10 instances by default. The profiles
// raise that to the fleet size on both sides; these tests prove it and show the default.
#include <gtest/gtest.h>

#include <cstdint>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <set>

#include "support/sample_factory.hpp"
#include "support/test_participant.hpp"
#include "support/test_reader.hpp"
#include "support/test_writer.hpp"

namespace skylink::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;
using testing::make_kpi;
using testing::make_test_participant;
using testing::TestReader;
using testing::TestWriter;

constexpr std::uint32_t kManyUavs = 2000;
constexpr std::int32_t kFastDdsDefaultMaxInstances = 10;

TEST(FleetInstances, TwoThousandUavsOnOneWriterAllArrive) {
  auto service = make_test_participant("service");
  auto agent = make_test_participant("agent");
  TestReader<msg::LinkKpi> reader(*agent);
  reader.init();
  TestWriter<msg::LinkKpi> writer(*service);
  writer.init();
  ASSERT_TRUE(writer.wait_discovery(1));

  for (std::uint32_t uav = 0; uav < kManyUavs; ++uav) {
    ASSERT_EQ(writer.send(make_kpi(uav, 0)), ReturnCode_t::RETCODE_OK) << "uav " << uav;
  }
  const auto received = reader.block_for(kManyUavs);
  ASSERT_EQ(received.size(), kManyUavs);
  std::set<std::uint32_t> uavs;
  for (const auto& sample : received) {
    uavs.insert(sample.data.uav_id());
  }
  EXPECT_EQ(uavs.size(), kManyUavs);
  EXPECT_EQ(*uavs.rbegin(), kManyUavs - 1);
}

// A writer left at Fast DDS's default resource limits refuses the 11th UAV. TRANSIENT_LOCAL
// keeps every written sample in the writer's history, so no instance slot is ever freed and
// the outcome is deterministic.
TEST(FleetInstances, WriterWithDefaultLimitsRefusesTheEleventhUav) {
  auto service = make_test_participant("service");
  TestWriter<msg::RegistrationStatus> writer(*service);
  writer.qos([](fdds::DataWriterQos& qos) {
    qos.resource_limits() = fdds::ResourceLimitsQosPolicy{};  // Fast DDS defaults
  });
  writer.init();
  ASSERT_EQ(writer.writer().get_qos().resource_limits().max_instances, kFastDdsDefaultMaxInstances);

  for (std::uint32_t uav = 0; uav < kFastDdsDefaultMaxInstances; ++uav) {
    ASSERT_EQ(writer.send(testing::make_status(uav)), ReturnCode_t::RETCODE_OK) << "uav " << uav;
  }
  // A RELIABLE writer waits max_blocking_time for an instance slot that never frees, then
  // gives up: RETCODE_TIMEOUT in Fast DDS 2.9.
  EXPECT_EQ(writer.send(testing::make_status(kFastDdsDefaultMaxInstances)),
            ReturnCode_t::RETCODE_TIMEOUT);
  // A known UAV still goes through: the limit is on instances, not samples.
  EXPECT_EQ(writer.send(testing::make_status(0)), ReturnCode_t::RETCODE_OK);
}

// A reader left at the default limits rejects samples of the 11th and later UAVs. Reliable
// delivery from one writer is in order, so UAVs 0..9 take the ten instance slots first; they
// stay ALIVE, so no slot is ever reclaimed and no later UAV can get in.
TEST(FleetInstances, ReaderWithDefaultLimitsRejectsUavsPastTheTenth) {
  constexpr std::uint32_t kUavs = 50;
  auto service = make_test_participant("service");
  auto agent = make_test_participant("agent");
  TestReader<msg::LinkKpi> reader(*agent);
  reader.qos(
      [](fdds::DataReaderQos& qos) { qos.resource_limits() = fdds::ResourceLimitsQosPolicy{}; });
  reader.init();
  TestWriter<msg::LinkKpi> writer(*service);
  writer.init();
  ASSERT_TRUE(writer.wait_discovery(1));

  for (std::uint32_t uav = 0; uav < kUavs; ++uav) {
    ASSERT_EQ(writer.send(make_kpi(uav, 0)), ReturnCode_t::RETCODE_OK);
  }
  ASSERT_TRUE(reader.wait_rejected(1));
  EXPECT_EQ(reader.rejected_status().last_reason, fdds::REJECTED_BY_INSTANCES_LIMIT);
  for (const auto& sample : reader.take_all()) {
    EXPECT_LT(sample.data.uav_id(), static_cast<std::uint32_t>(kFastDdsDefaultMaxInstances));
  }
}

}  // namespace
}  // namespace skylink::dds
