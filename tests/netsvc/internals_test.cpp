// The service's small parts: loop-latency percentiles, the rate-limited log, the summary line,
// the worker pool and the timer thread (no sleeps: every wait is on a condition).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <vector>

#include "latency_window.hpp"
#include "rate_limited_log.hpp"
#include "skylink/netsvc/service_stats.hpp"
#include "timer_thread.hpp"
#include "worker_pool.hpp"

namespace skylink::netsvc {
namespace {

using Clock = std::chrono::steady_clock;

TEST(LatencyWindow, NearestRankPercentiles) {
  LatencyWindow window;
  // 1, 2, ..., 200 ms: nearest rank p50 = the 100th value, p99 = the 198th (ceil(0.99 * 200)).
  for (int i = 200; i >= 1; --i) window.add(i);
  const LatencySummary peek = window.peek();
  EXPECT_EQ(peek.count, 200u);
  EXPECT_EQ(peek.p50_ms, 100.0);
  EXPECT_EQ(peek.p99_ms, 198.0);
  const LatencySummary taken = window.take();
  EXPECT_EQ(taken.p50_ms, 100.0);
  EXPECT_EQ(window.take().count, 0u);  // take() starts a new period
  window.add(3.5);
  const LatencySummary one = window.take();
  EXPECT_EQ(one.p50_ms, 3.5);
  EXPECT_EQ(one.p99_ms, 3.5);
}

TEST(RateLimitedLog, BurstThenCountsUntilTheNextWindow) {
  RateLimitedLog<2> log(3, std::chrono::seconds(1));
  const Clock::time_point t0 = Clock::now();
  int logged = 0;
  for (int i = 0; i < 10; ++i) logged += log.check(0, t0).log ? 1 : 0;
  EXPECT_EQ(logged, 3);
  EXPECT_TRUE(log.check(1, t0).log);  // reasons are apart
  const auto next = log.check(0, t0 + std::chrono::seconds(1));
  EXPECT_TRUE(next.log);
  EXPECT_EQ(next.suppressed, 7u);
  for (int i = 0; i < 5; ++i) log.check(0, t0 + std::chrono::seconds(1));
  EXPECT_EQ(log.drain(t0 + std::chrono::seconds(1))[0], 3u);  // 2 more logged, 3 held back
}

TEST(ServiceSummary, OneLineWithRatesAndDrops) {
  ServiceStats before;
  ServiceStats now;
  now.uavs = {1, 2, 3, 0, 4};
  now.kpis_published = 500;
  now.commands_received = 1000;
  now.commands_dropped = {5, 6, 7, 8, 9, 0, 1, 2, 3};
  now.command_batches_received = 11;
  now.kpi_batches_published = 12;
  now.missions_done = 30;
  now.registrations_accepted = 40;
  now.rejections = {0, 1, 0, 2, 0, 0, 3, 0, 0, 0};
  now.commands_replayed = 13;
  now.kpis_superseded = 14;
  LatencySummary latency;
  latency.count = 500;
  latency.p50_ms = 0.25;
  latency.p99_ms = 2.5;
  const std::string line = format_summary(now, before, 2.0, latency);
  EXPECT_EQ(
      line,
      "uavs registered=1 flying=2 done=3 failed=0 expired=4 (since start: done=30 "
      "expired=0 failed=0) kpi/s=250.0 cmd/s=500.0 loop_p50_ms=0.250 loop_p99_ms=2.500 "
      "loops=500 registrations accepted=40 rejected=6 batches in=11 out=12 resumed replayed=13 "
      "superseded=14 dropped unknown=5 "
      "done=6 wrong_segment=7 "
      "bad_speed=8 wrong_writer=9 shutting_down=0 batch_duplicate=1 batch_bound=2 "
      "wrong_batch=3");
  EXPECT_EQ(now.dropped_total(), 41u);
}

TEST(WorkerPool, RunsEveryTaskAndStopDrainsTheQueue) {
  WorkerPool pool;
  pool.start(3, "worker");
  EXPECT_EQ(pool.threads(), 3);
  std::atomic<int> ran{0};
  for (int i = 0; i < 1000; ++i) {
    ASSERT_TRUE(pool.post([&ran](SamplerCache&) { ran.fetch_add(1); }));
  }
  ASSERT_TRUE(pool.post([](SamplerCache&) { throw std::runtime_error("logged, not fatal"); }));
  pool.stop();
  EXPECT_EQ(ran.load(), 1000);
  EXPECT_FALSE(pool.post([](SamplerCache&) {}));
}

TEST(TimerThread, OneShotsInDueOrderAndFlush) {
  TimerThread timer;
  std::mutex mutex;
  std::condition_variable cv;
  std::vector<int> order;
  const auto record = [&](int id) {
    return [&, id] {
      {
        const std::lock_guard lock(mutex);
        order.push_back(id);
      }
      cv.notify_all();
    };
  };
  timer.start("netsvc");
  const Clock::time_point now = Clock::now();
  ASSERT_TRUE(timer.schedule(now - std::chrono::milliseconds(1), record(2)));
  ASSERT_TRUE(timer.schedule(now - std::chrono::milliseconds(2), record(1)));
  {
    std::unique_lock lock(mutex);
    ASSERT_TRUE(cv.wait_for(lock, std::chrono::seconds(30), [&] { return order.size() == 2; }));
  }
  EXPECT_EQ(order, (std::vector<int>{1, 2}));
  // Far in the future: flush runs it now, in this thread; afterwards schedule refuses.
  ASSERT_TRUE(timer.schedule(now + std::chrono::hours(1), record(3)));
  timer.flush();
  EXPECT_EQ(order, (std::vector<int>{1, 2, 3}));
  EXPECT_FALSE(timer.schedule(now, record(4)));
  timer.stop();
}

TEST(TimerThread, PeriodicTasksRun) {
  TimerThread timer;
  std::mutex mutex;
  std::condition_variable cv;
  int ticks = 0;
  timer.every(std::chrono::milliseconds(1), [&] {
    {
      const std::lock_guard lock(mutex);
      ++ticks;
    }
    cv.notify_all();
  });
  timer.start("netsvc");
  std::unique_lock lock(mutex);
  EXPECT_TRUE(cv.wait_for(lock, std::chrono::seconds(30), [&] { return ticks >= 3; }));
  lock.unlock();
  timer.stop();
}

}  // namespace
}  // namespace skylink::netsvc
