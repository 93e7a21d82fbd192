// The fleet store against a recording publisher and a clock advanced by hand (fleet_fakes.hpp):
// the fixture of fleet_store_test.cpp and fleet_store_resume_test.cpp.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <variant>
#include <vector>

#include "fleet_fakes.hpp"
#include "fleet_store.hpp"

namespace skylink::netsvc::testing {

using namespace std::chrono_literals;

class FleetStoreTest : public ::testing::Test {
 protected:
  FleetStoreTest() {
    StoreLimits limits;
    limits.max_uavs = 4;
    limits.command_deadline = 10s;
    limits.linger = 5s;
    limits.keep_early_commands = true;  // as with service.resume
    store.set_limits(limits);
    store.set_flyer([this](const SegmentTicket& ticket) { kept_tickets.push_back(ticket); });
  }

  RegistrationRequest request(std::uint32_t id, const dds::WriterGuid& writer,
                              bool same_mission = false) {
    RegistrationRequest r;
    r.uav_id = id;
    r.writer = writer;
    r.same_mission = [same_mission](const MissionIdentity&, const Trajectory&) {
      return same_mission;
    };
    return r;
  }

  // A new mission for `id`, as the registration desk admits it.
  void register_uav(std::uint32_t id, const dds::WriterGuid& writer = owner,
                    std::uint64_t seed = 1) {
    ASSERT_EQ(store.answer(request(id, writer)), Admission::new_mission);
    store.admit(request(id, writer), prepared_mission(seed));
  }

  FleetStore::CommandOutcome command(std::uint32_t id, std::uint32_t segment, double speed_mps,
                                     const dds::WriterGuid& writer = owner) {
    return store.accept_command({id, segment, speed_mps, writer, clock.now(), std::nullopt});
  }

  SegmentTicket accept(std::uint32_t id, std::uint32_t segment, double speed_mps = 1.0) {
    FleetStore::CommandOutcome outcome = command(id, segment, speed_mps);
    EXPECT_TRUE(std::holds_alternative<SegmentTicket>(outcome))
        << "seg " << segment << ": dropped " << drop_reason_name(std::get<DropReason>(outcome));
    return std::get<SegmentTicket>(outcome);
  }

  // Flies segment `segment` of `id` at 1 m/s (always feasible: the speed it enters with).
  void fly_segment(std::uint32_t id, std::uint32_t segment) {
    const SegmentTicket ticket = accept(id, segment);
    ASSERT_TRUE(store.complete_segment(ticket, fly(ticket)));
  }

  DropReason dropped(const FleetStore::CommandOutcome& outcome) {
    EXPECT_TRUE(std::holds_alternative<DropReason>(outcome));
    return std::get<DropReason>(outcome);
  }

  ServiceStats stats() const {
    ServiceStats s;
    counters.fill(s);
    store.fill(s);
    return s;
  }

  static inline const dds::WriterGuid owner = writer_guid(1);
  static inline const dds::WriterGuid intruder = writer_guid(2);

  // The tickets the store made from kept commands (resume), in order.
  std::vector<SegmentTicket> kept_tickets;
  FakeClock clock;
  RecordingPublisher publisher;
  Counters counters;
  ChangeNotifier changes;
  FleetStore store{publisher, counters, changes, clock.function()};
};

}  // namespace skylink::netsvc::testing
