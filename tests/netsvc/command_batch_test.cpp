// A SpeedCommandBatch against the fleet store (recording publisher, clock by hand): each
// malformed entry is refused with its reason and the other UAVs of the batch are served.
// Then the KPI batcher: a round goes out when its last expected KPI is in, a slow UAV holds
// the others no longer than the bound, and the instance goes with its last member.
#include "command_batch.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <optional>
#include <variant>
#include <vector>

#include "fleet_fakes.hpp"
#include "kpi_batcher.hpp"

namespace skylink::netsvc::testing {
namespace {

using namespace std::chrono_literals;

constexpr std::uint32_t kBatch = 7;

class CommandBatchTest : public ::testing::Test {
 protected:
  CommandBatchTest() {
    StoreLimits limits;
    limits.max_uavs = 10;
    store.set_limits(limits);
  }

  void register_uav(std::uint32_t id, const dds::WriterGuid& writer, std::uint32_t batch_id) {
    RegistrationRequest r;
    r.uav_id = id;
    r.writer = writer;
    r.batch_id = batch_id;
    r.same_mission = [](const MissionIdentity&, const Trajectory&) { return false; };
    ASSERT_EQ(store.answer(r), Admission::new_mission);
    store.admit(r, prepared_mission(id));
  }

  static msg::SpeedCommandBatch batch(std::uint32_t batch_id,
                                      const std::vector<std::uint32_t>& uav_ids) {
    msg::SpeedCommandBatch b;
    b.batch_id(batch_id);
    for (const std::uint32_t id : uav_ids) {
      msg::SpeedCommand c;
      c.uav_id(id);
      c.segment_index(0);
      c.speed_mps(1.0);  // the speed each UAV enters with: always feasible
      b.commands().push_back(c);
    }
    return b;
  }

  // Each entry's outcome: "ok" for a ticket, else the drop reason's name.
  std::vector<std::string> outcomes(const msg::SpeedCommandBatch& b, const dds::WriterGuid& w,
                                    std::size_t max_entries = msg::MAX_BATCH_UAVS) {
    std::vector<std::string> names;
    for (const auto& o : accept_command_batch(store, b, w, clock.now(), max_entries)) {
      names.push_back(std::holds_alternative<SegmentTicket>(o)
                          ? "ok"
                          : drop_reason_name(std::get<DropReason>(o)));
    }
    return names;
  }

  std::uint64_t dropped(DropReason reason) const {
    ServiceStats s;
    counters.fill(s);
    return s.dropped(reason);
  }

  static inline const dds::WriterGuid agent = writer_guid(1);
  static inline const dds::WriterGuid other = writer_guid(2);

  FakeClock clock;
  RecordingPublisher publisher;
  Counters counters;
  ChangeNotifier changes;
  FleetStore store{publisher, counters, changes, clock.function()};
};

using Names = std::vector<std::string>;

TEST_F(CommandBatchTest, ServesEveryEntryOfAWellFormedBatch) {
  register_uav(1, agent, kBatch);
  register_uav(2, agent, kBatch);
  EXPECT_EQ(outcomes(batch(kBatch, {2, 1}), agent), (Names{"ok", "ok"}));
}

TEST_F(CommandBatchTest, RefusesEveryEntryOfADuplicatedUavAndServesTheOthers) {
  register_uav(1, agent, kBatch);
  register_uav(2, agent, kBatch);
  EXPECT_EQ(outcomes(batch(kBatch, {1, 2, 1}), agent),
            (Names{"batch_duplicate", "ok", "batch_duplicate"}));
  EXPECT_EQ(dropped(DropReason::batch_duplicate), 2u);
}

TEST_F(CommandBatchTest, RefusesTheEntriesPastTheBound) {
  register_uav(1, agent, kBatch);
  register_uav(2, agent, kBatch);
  register_uav(3, agent, kBatch);
  EXPECT_EQ(outcomes(batch(kBatch, {1, 2, 3}), agent, 2), (Names{"ok", "ok", "batch_bound"}));
  EXPECT_EQ(dropped(DropReason::batch_bound), 1u);
  // A duplicate past the bound is refused for the bound only: the entries within are served.
  EXPECT_EQ(check_batch_entries({4, 5, 4}, kBatch, 2),
            (std::vector<std::optional<DropReason>>{std::nullopt, std::nullopt,
                                                    DropReason::batch_bound}));
}

TEST_F(CommandBatchTest, RefusesAnUnknownUav) {
  register_uav(1, agent, kBatch);
  EXPECT_EQ(outcomes(batch(kBatch, {99, 1}), agent), (Names{"unknown", "ok"}));
}

TEST_F(CommandBatchTest, RefusesAUavOfAnotherParticipantForThatUavAlone) {
  register_uav(1, agent, kBatch);
  register_uav(2, other, kBatch);  // the same batch_id, another participant's batch
  EXPECT_EQ(outcomes(batch(kBatch, {1, 2}), agent), (Names{"ok", "wrong_writer"}));
  EXPECT_EQ(dropped(DropReason::wrong_writer), 1u);
}

TEST_F(CommandBatchTest, RefusesAUavOfAnotherBatchOrOfThePerUavTopics) {
  register_uav(1, agent, kBatch);
  register_uav(2, agent, kBatch + 1);
  register_uav(3, agent, 0);
  EXPECT_EQ(outcomes(batch(kBatch, {1, 2, 3}), agent), (Names{"ok", "wrong_batch", "wrong_batch"}));
  // Batch 0 names no batch: nothing in it is served, not even a per-UAV UAV's command.
  EXPECT_EQ(outcomes(batch(0, {3}), agent), (Names{"wrong_batch"}));
  EXPECT_EQ(dropped(DropReason::wrong_batch), 3u);
}

TEST_F(CommandBatchTest, TicketsAndKpisCarryTheBatch) {
  register_uav(1, agent, kBatch);
  const auto o = accept_command_batch(store, batch(kBatch, {1}), agent, clock.now());
  const auto& ticket = std::get<SegmentTicket>(o.at(0));
  EXPECT_EQ(ticket.batch.batch_id, kBatch);
  EXPECT_EQ(ticket.batch.owner, agent.guidPrefix);
  publisher.take();
  ASSERT_TRUE(store.complete_segment(ticket, fly(ticket)));
  const auto events = publisher.take();
  ASSERT_EQ(events.size(), 1u);
  const auto& kpi = as<SegmentKpi>(events[0]);
  EXPECT_EQ(kpi.batch.batch_id, kBatch);
  EXPECT_TRUE(kpi.joins_batch);
}

// --- the KPI batcher ---------------------------------------------------------------------

class KpiBatcherTest : public ::testing::Test {
 protected:
  KpiBatcherTest() {
    batcher.set_schedule([this](KpiBatcher::Clock::time_point, std::function<void()> task) {
      timers.push_back(std::move(task));
      return true;
    });
  }

  static msg::LinkKpi kpi(std::uint32_t id) {
    msg::LinkKpi k;
    k.uav_id(id);
    return k;
  }

  std::vector<std::vector<std::uint32_t>> sent;
  std::vector<BatchKey> disposed;
  std::vector<std::function<void()>> timers;
  BatchKey key{kBatch, writer_guid(1).guidPrefix};
  KpiBatcher batcher{[this](const BatchKey&, std::uint32_t, std::vector<msg::LinkKpi> kpis) {
                       std::vector<std::uint32_t> ids;
                       for (const auto& k : kpis) ids.push_back(k.uav_id());
                       sent.push_back(ids);
                       return true;
                     },
                     [this](const BatchKey& b) { disposed.push_back(b); }, 3};
};

TEST_F(KpiBatcherTest, SendsARoundWhenItsLastExpectedKpiIsIn) {
  batcher.expect(key, 2);
  batcher.add(key, kpi(1), true);
  EXPECT_TRUE(sent.empty());
  batcher.add(key, kpi(2), true);
  EXPECT_EQ(sent, (std::vector<std::vector<std::uint32_t>>{{1, 2}}));
  ASSERT_EQ(timers.size(), 1u);
  timers[0]();  // the bound of a round sent already: nothing more
  EXPECT_EQ(sent.size(), 1u);
}

TEST_F(KpiBatcherTest, ASlowUavHoldsTheOthersNoLongerThanTheBound) {
  batcher.expect(key, 3);
  batcher.add(key, kpi(1), true);
  batcher.add(key, kpi(2), true);
  EXPECT_TRUE(sent.empty());
  ASSERT_EQ(timers.size(), 1u);
  timers[0]();
  EXPECT_EQ(sent, (std::vector<std::vector<std::uint32_t>>{{1, 2}}));
  batcher.add(key, kpi(3), true);  // the slow one, last of its round: at once
  EXPECT_EQ(sent.back(), std::vector<std::uint32_t>{3});
}

TEST_F(KpiBatcherTest, SplitsAtTheBoundAndSkipsFailedSegments) {
  batcher.expect(key, 5);
  for (std::uint32_t id = 1; id <= 4; ++id) batcher.add(key, kpi(id), true);
  EXPECT_EQ(sent, (std::vector<std::vector<std::uint32_t>>{{1, 2, 3}}));  // a full sample
  batcher.skip(key);  // the fifth failed: the round is complete
  EXPECT_EQ(sent.back(), std::vector<std::uint32_t>{4});
}

TEST_F(KpiBatcherTest, DisposesTheInstanceWithItsLastMember) {
  batcher.add(key, kpi(1), true);
  batcher.add(key, kpi(2), true);
  batcher.leave(key);
  EXPECT_TRUE(disposed.empty());
  batcher.leave(key);
  ASSERT_EQ(disposed.size(), 1u);
  EXPECT_EQ(disposed[0], key);
}

}  // namespace
}  // namespace skylink::netsvc::testing
