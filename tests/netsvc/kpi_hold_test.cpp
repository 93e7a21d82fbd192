// The KPI hold: a flown segment is held while its agent's link_kpi reader is not matched, and
// released when that participant's reader matches, at its deadline, or when the hold closes.
// Also the realtime clock's due queue, which hands segments on at their due time.
#include "kpi_hold.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <vector>

#include "due_queue.hpp"
#include "fleet_fakes.hpp"

namespace skylink::netsvc::testing {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

SegmentTicket ticket_of(std::uint32_t uav_id, const dds::WriterGuid& owner,
                        std::uint32_t segment = 0) {
  SegmentTicket ticket;
  ticket.uav_id = uav_id;
  ticket.segment_index = segment;
  ticket.owner = owner;
  return ticket;
}

FlownSegment flown_segment(std::size_t index) {
  FlownSegment flown;
  flown.segment.index = index;
  flown.segment.energy_J = 100.0 + static_cast<double>(index);
  flown.next_feasible_arms = {0, 1, 2};
  return flown;
}

std::vector<std::uint32_t> uavs_of(const std::vector<KpiHold::Held>& held) {
  std::vector<std::uint32_t> ids;
  for (const KpiHold::Held& h : held) ids.push_back(h.ticket.uav_id);
  return ids;
}

class KpiHoldTest : public ::testing::Test {
 protected:
  bool hold(std::uint32_t uav_id, const dds::WriterGuid& owner, Clock::time_point deadline) {
    FlownSegment flown = flown_segment(uav_id);
    return hold_.hold(ticket_of(uav_id, owner), flown, deadline);
  }

  const Clock::time_point t0 = Clock::time_point{} + 1h;
  const dds::WriterGuid agent_a = writer_guid(1);
  const dds::WriterGuid agent_b = writer_guid(2);
  RecordingPublisher publisher;
  KpiHold hold_{publisher};
};

TEST_F(KpiHoldTest, HoldsOnlyWhileTheAgentsReaderIsNotMatched) {
  publisher.matched.insert(agent_b.guidPrefix);
  FlownSegment flown = flown_segment(4);
  EXPECT_FALSE(hold_.hold(ticket_of(2, agent_b), flown, t0));
  EXPECT_EQ(flown.segment.index, 4u);  // left to the caller
  EXPECT_EQ(hold_.size(), 0u);
  EXPECT_TRUE(hold_.hold(ticket_of(1, agent_a), flown, t0));
  EXPECT_EQ(hold_.size(), 1u);
}

TEST_F(KpiHoldTest, ReleasesAParticipantsSegmentsWhenItsReaderMatches) {
  ASSERT_TRUE(hold(1, agent_a, t0 + 10s));
  ASSERT_TRUE(hold(2, agent_b, t0 + 10s));
  ASSERT_TRUE(hold(3, writer_guid(1, 7), t0 + 10s));  // another writer of agent a's process
  EXPECT_EQ(hold_.size(), 3u);
  std::vector<std::uint32_t> released = uavs_of(hold_.release(writer_guid(1, 42), false));
  std::sort(released.begin(), released.end());
  EXPECT_EQ(released, (std::vector<std::uint32_t>{1, 3}));
  EXPECT_EQ(hold_.size(), 1u);
  EXPECT_TRUE(hold_.release(agent_a, false).empty());
  const auto rest = hold_.release(agent_b, false);
  ASSERT_EQ(rest.size(), 1u);
  EXPECT_EQ(rest[0].ticket.uav_id, 2u);
  EXPECT_EQ(rest[0].flown.segment.index, 2u);  // what was flown comes back whole
  EXPECT_EQ(rest[0].flown.next_feasible_arms, (std::vector<std::size_t>{0, 1, 2}));
  // Its deadline entry lapses: nothing comes out later.
  EXPECT_TRUE(hold_.release_due(t0 + 1h).empty());
}

TEST_F(KpiHoldTest, ReleasesAtTheDeadlineRegardless) {
  ASSERT_TRUE(hold(1, agent_a, t0 + 10s));
  ASSERT_TRUE(hold(2, agent_a, t0 + 5s));
  EXPECT_TRUE(hold_.release_due(t0 + 5s - 1ns).empty());
  EXPECT_EQ(uavs_of(hold_.release_due(t0 + 5s)), std::vector<std::uint32_t>{2});
  EXPECT_EQ(hold_.size(), 1u);
  EXPECT_EQ(uavs_of(hold_.release_due(t0 + 20s)), std::vector<std::uint32_t>{1});
  EXPECT_EQ(hold_.size(), 0u);
}

TEST_F(KpiHoldTest, AReleasedUavHeldAgainKeepsOnlyItsNewDeadline) {
  ASSERT_TRUE(hold(1, agent_a, t0 + 5s));
  ASSERT_EQ(hold_.release(agent_a, false).size(), 1u);
  ASSERT_TRUE(hold(1, agent_a, t0 + 20s));           // its next segment, held again
  EXPECT_TRUE(hold_.release_due(t0 + 10s).empty());  // the first deadline no longer applies
  EXPECT_EQ(uavs_of(hold_.release_due(t0 + 20s)), std::vector<std::uint32_t>{1});
}

TEST_F(KpiHoldTest, CloseReleasesEverythingAndHoldsNothingUntilOpen) {
  ASSERT_TRUE(hold(1, agent_a, t0 + 10s));
  ASSERT_TRUE(hold(2, agent_b, t0 + 10s));
  EXPECT_EQ(hold_.close().size(), 2u);
  EXPECT_EQ(hold_.size(), 0u);
  EXPECT_FALSE(hold(3, agent_a, t0 + 10s));
  EXPECT_TRUE(hold_.release_due(t0 + 1h).empty());
  hold_.open();
  EXPECT_TRUE(hold(3, agent_a, t0 + 10s));
}

TEST(DueQueue, FlushHandsOnWhatIsQueuedInDueOrder) {
  DueQueue<int> queue;
  std::vector<int> handled;  // flush runs in this thread
  queue.start([&](int& item) { handled.push_back(item); }, "worker");
  const Clock::time_point far = Clock::now() + 1h;
  for (int i : {3, 1, 2}) {
    int item = i;
    ASSERT_TRUE(queue.push(far + std::chrono::seconds(i), item));
  }
  int same = 4;
  ASSERT_TRUE(queue.push(far + 3s, same));  // after 3: FIFO among equal times
  queue.flush();
  EXPECT_EQ(handled, (std::vector<int>{1, 2, 3, 4}));
  int late = 5;
  EXPECT_FALSE(queue.push(far, late));  // refused while flushing: the caller keeps it
  EXPECT_EQ(late, 5);
  queue.stop();
}

TEST(DueQueue, HandsOnAnItemWhenItIsDue) {
  DueQueue<int> queue;
  std::mutex mutex;
  std::condition_variable cv;
  std::vector<int> handled;
  queue.start(
      [&](int& item) {
        const std::lock_guard lock(mutex);
        handled.push_back(item);
        cv.notify_all();
      },
      "worker");
  int item = 7;
  ASSERT_TRUE(queue.push(Clock::now(), item));
  std::unique_lock lock(mutex);
  EXPECT_TRUE(cv.wait_for(lock, 30s, [&] { return !handled.empty(); }));
  EXPECT_EQ(handled, std::vector<int>{7});
  lock.unlock();
  queue.stop();
}

}  // namespace
}  // namespace skylink::netsvc::testing
