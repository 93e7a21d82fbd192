// Fakes for the unit tests of the fleet's parts (no DDS, no sleeps): a clock advanced by hand,
// a publisher that records the events and says which participants have a matched KPI reader,
// writer GUIDs, and missions of a small world flown with core.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <set>
#include <utility>
#include <variant>
#include <vector>

#include "fleet_publisher.hpp"
#include "fleet_store.hpp"
#include "service_fixture.hpp"  // small_scenario(): 6 segments over a few cells, exact model
#include "skylink/config/scenario.hpp"
#include "skylink/mission/mission_world.hpp"

namespace skylink::netsvc::testing {

class FakeClock {
 public:
  using Clock = std::chrono::steady_clock;
  Clock::time_point now() const { return now_; }
  void advance(Clock::duration d) { now_ += d; }
  // For FleetStore's injected clock.
  FleetStore::Now function() {
    return [this] { return now_; };
  }

 private:
  Clock::time_point now_ = Clock::time_point{} + std::chrono::hours(1);
};

class RecordingPublisher final : public FleetPublisher {
 public:
  // The event counts as written when publish() returns: after on_publish.
  bool publish(const FleetEvent& event) override {
    if (on_publish) on_publish(event);
    events.push_back(event);
    return true;
  }
  bool kpi_reader_of(const dds::WriterGuid& participant, bool batched) const override {
    return (batched ? matched_batch : matched).count(participant.guidPrefix) != 0;
  }
  void expect_batch_kpis(const BatchKey& batch, std::size_t commands) override {
    expected.emplace_back(batch, commands);
  }

  // The events since the last take().
  std::vector<FleetEvent> take() {
    std::vector<FleetEvent> out;
    out.swap(events);
    return out;
  }

  std::vector<FleetEvent> events;
  std::set<eprosima::fastrtps::rtps::GuidPrefix_t> matched;        // link_kpi readers
  std::set<eprosima::fastrtps::rtps::GuidPrefix_t> matched_batch;  // link_kpi_batch readers
  std::vector<std::pair<BatchKey, std::size_t>> expected;          // expect_batch_kpis calls
  std::function<void(const FleetEvent&)> on_publish;               // runs inside publish()
};

// A DataWriter `entity` of participant `participant`.
inline dds::WriterGuid writer_guid(std::uint8_t participant, std::uint8_t entity = 1) {
  dds::WriterGuid guid;
  guid.guidPrefix.value[0] = participant;
  guid.entityId.value[3] = entity;
  return guid;
}

inline std::shared_ptr<const MissionWorld> tiny_world() {
  static const auto world = std::make_shared<const MissionWorld>(small_scenario());
  return world;
}

inline PreparedMission prepared_mission(std::uint64_t seed) {
  PreparedMission prepared;
  prepared.world = tiny_world();
  prepared.identity.v_step_mps = small_scenario().uav.v_step_mps;
  prepared.identity.rd_seed = seed;
  prepared.mission = std::make_shared<Mission>(prepared.world->make_mission(seed));
  return prepared;
}

// Flies the ticket's segment with core, as a worker does.
inline FlownSegment fly(const SegmentTicket& ticket) {
  const std::unique_ptr<LinkSampler> sampler = ticket.world->make_exact_sampler();
  FlownSegment flown;
  flown.segment = ticket.mission->fly_segment(ticket.arm, *sampler);
  flown.next_feasible_arms = ticket.mission->feasible_arms();
  return flown;
}

template <class T>
const T& as(const FleetEvent& event) {
  return std::get<T>(event);
}

}  // namespace skylink::netsvc::testing
