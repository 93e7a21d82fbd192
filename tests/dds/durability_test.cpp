// TRANSIENT_LOCAL on the registration topics: a service that starts late, or restarts, gets
// every live registration again, and only the latest one per UAV (KEEP_LAST 1).
#include <gtest/gtest.h>

#include <map>

#include "support/sample_factory.hpp"
#include "support/test_participant.hpp"
#include "support/test_reader.hpp"
#include "support/test_writer.hpp"

namespace skylink::dds {
namespace {

using eprosima::fastrtps::types::ReturnCode_t;
using testing::make_registration;
using testing::make_test_participant;
using testing::TestReader;
using testing::TestWriter;

constexpr std::uint32_t kUavs = 5;

std::map<std::uint32_t, msg::Registration> by_uav(
    const std::vector<testing::Received<msg::Registration>>& samples) {
  std::map<std::uint32_t, msg::Registration> out;
  for (const auto& sample : samples) {
    out[sample.data.uav_id()] = sample.data;
  }
  return out;
}

class RegistrationDurability : public ::testing::Test {
 protected:
  void SetUp() override {
    writer_.init();
    for (std::uint32_t uav = 1; uav <= kUavs; ++uav) {
      ASSERT_EQ(writer_.send(make_registration(uav)), ReturnCode_t::RETCODE_OK);
    }
    // UAV 3 registers again: KEEP_LAST 1 keeps only this one.
    msg::Registration again = make_registration(3);
    again.altitude_m(200.0);
    ASSERT_EQ(writer_.send(again), ReturnCode_t::RETCODE_OK);
  }

  // Every registration written before `service` existed arrives, the latest per UAV.
  void expect_all_registrations(Participant& service) {
    TestReader<msg::Registration> reader(service);
    reader.init();
    const auto received = reader.block_for(kUavs);
    ASSERT_EQ(received.size(), kUavs);
    const auto registrations = by_uav(received);
    ASSERT_EQ(registrations.size(), kUavs);
    for (std::uint32_t uav = 1; uav <= kUavs; ++uav) {
      ASSERT_EQ(registrations.count(uav), 1U) << "uav " << uav;
    }
    EXPECT_EQ(registrations.at(3).altitude_m(), 200.0);
    EXPECT_TRUE(registrations.at(1) == make_registration(1));
  }

  std::unique_ptr<Participant> agent_ = make_test_participant("agent");
  TestWriter<msg::Registration> writer_{*agent_};
};

TEST_F(RegistrationDurability, LateJoiningServiceGetsEveryRegistration) {
  auto service = make_test_participant("service");
  expect_all_registrations(*service);
}

TEST_F(RegistrationDurability, RestartedServiceGetsThemAgain) {
  {
    auto service = make_test_participant("service");
    expect_all_registrations(*service);
  }  // the service goes away: participant and reader deleted
  auto restarted = make_test_participant("service_restarted");
  expect_all_registrations(*restarted);
}

TEST(StatusDurability, LateAgentReaderGetsItsStatus) {
  auto service = make_test_participant("service");
  TestWriter<msg::RegistrationStatus> writer(*service);
  writer.init();
  const msg::RegistrationStatus status = testing::make_status(9);
  ASSERT_EQ(writer.send(status), ReturnCode_t::RETCODE_OK);

  auto agent = make_test_participant("agent");
  TestReader<msg::RegistrationStatus> reader(*agent);
  reader.init();
  const auto received = reader.block_for(1);
  ASSERT_EQ(received.size(), 1U);
  EXPECT_TRUE(received[0].data == status);
}

}  // namespace
}  // namespace skylink::dds
