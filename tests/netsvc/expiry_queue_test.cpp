// The deadline queue: popped earliest first and only once due, FIFO among equal deadlines.
#include "expiry_queue.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <vector>

namespace skylink::netsvc {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::seconds;

enum class Kind { a, b };
using Queue = ExpiryQueue<Kind>;

std::vector<std::uint32_t> pop_all(Queue& queue, Clock::time_point now) {
  std::vector<std::uint32_t> ids;
  while (const auto entry = queue.pop_due(now)) ids.push_back(entry->uav_id);
  return ids;
}

TEST(ExpiryQueue, PopsWhatIsDueEarliestFirst) {
  const Clock::time_point t0 = Clock::time_point{} + seconds(100);
  Queue queue;
  queue.push({t0 + seconds(5), 5, 1, Kind::a});
  queue.push({t0 + seconds(1), 1, 1, Kind::b});
  queue.push({t0 + seconds(3), 3, 1, Kind::a});
  EXPECT_TRUE(pop_all(queue, t0).empty());  // nothing due yet
  EXPECT_EQ(queue.size(), 3u);
  EXPECT_EQ(pop_all(queue, t0 + seconds(3)), (std::vector<std::uint32_t>{1, 3}));  // at = due
  EXPECT_EQ(pop_all(queue, t0 + seconds(4)), std::vector<std::uint32_t>{});
  const auto last = queue.pop_due(t0 + seconds(9));
  ASSERT_TRUE(last.has_value());
  EXPECT_EQ(last->uav_id, 5u);
  EXPECT_EQ(last->kind, Kind::a);
  EXPECT_EQ(last->deadline, t0 + seconds(5));
  EXPECT_TRUE(queue.empty());
}

TEST(ExpiryQueue, EqualDeadlinesComeOutInPushOrder) {
  const Clock::time_point t = Clock::time_point{} + seconds(7);
  Queue queue;
  for (std::uint32_t id : {4u, 2u, 9u, 1u, 7u}) queue.push({t, id, id, Kind::a});
  EXPECT_EQ(pop_all(queue, t), (std::vector<std::uint32_t>{4, 2, 9, 1, 7}));
}

TEST(ExpiryQueue, KeepsTheGenerationForLazyInvalidation) {
  const Clock::time_point t = Clock::time_point{} + seconds(7);
  Queue queue;
  queue.push({t, 3, 11, Kind::a});
  queue.push({t + seconds(1), 3, 12, Kind::a});  // the same UAV, a later generation
  const auto first = queue.pop_due(t + seconds(1));
  const auto second = queue.pop_due(t + seconds(1));
  ASSERT_TRUE(first && second);
  EXPECT_EQ(first->generation, 11u);
  EXPECT_EQ(second->generation, 12u);
  queue.push({t, 1, 1, Kind::b});
  queue.clear();
  EXPECT_FALSE(queue.pop_due(t + seconds(100)).has_value());
}

}  // namespace
}  // namespace skylink::netsvc
