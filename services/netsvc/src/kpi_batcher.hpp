// The KPIs of batched UAVs (Registration::batch_id != 0), gathered per batch and sent as one
// LinkKpiBatch per round (batch.idl). A batch is flushed
//   - when every command its command batches brought (expect) has given its KPI (add) or
//     failed (skip): the round is complete;
//   - when MAX_BATCH_UAVS KPIs are pending: that many go in one sample, at once;
//   - at the latest kFlushBound after its first pending KPI, so that a slow or missing UAV
//     does not hold the others' KPIs (the timer thread, schedule()).
// The batch instance is disposed when its last member leaves (a UAV joins with its first KPI,
// leaves when its KPI instance would be disposed). Thread-safe; send and dispose run with no
// lock held. Knows nothing of DDS writers: FleetWriters gives it the two functions.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <vector>

#include "fleet_events.hpp"
#include "skylink/kpi.h"

namespace skylink::netsvc {

class KpiBatcher {
 public:
  using Clock = std::chrono::steady_clock;
  // Writes one sample of the batch; false if the write failed (logged by the sender).
  using Send = std::function<bool(const BatchKey&, std::uint32_t round, std::vector<msg::LinkKpi>)>;
  using Dispose = std::function<void(const BatchKey&)>;
  // Runs the task at the time; false if it cannot (the caller then flushes at once).
  using Schedule = std::function<bool(Clock::time_point, std::function<void()>)>;

  // 2 ms: a round of a lock-step batch whose commands all came in one sample completes in
  // about (its UAVs x ~50 us of model) / workers; the bound only cuts a round that waits
  // for a slow or lost UAV, and costs a 2 ms loop to the UAVs of that round.
  static constexpr Clock::duration kFlushBound = std::chrono::milliseconds(2);

  KpiBatcher(Send send, Dispose dispose, std::size_t max_entries,
             Clock::duration bound = kFlushBound);

  // Set once before any KPI is added (the service's timer); empty: every KPI goes at once.
  void set_schedule(Schedule schedule) { schedule_ = std::move(schedule); }

  // `commands` accepted commands of a SpeedCommandBatch of this batch: their KPIs are expected.
  void expect(const BatchKey& batch, std::size_t commands);
  // A flown segment's KPI; `joins`: the UAV's first KPI in this batch.
  void add(const BatchKey& batch, msg::LinkKpi kpi, bool joins);
  // An expected segment failed: no KPI will come.
  void skip(const BatchKey& batch);
  // A member's end; the last one's disposes the batch instance (after its pending KPIs).
  void leave(const BatchKey& batch);
  // Sends every pending KPI now (deactivate).
  void flush_all();

 private:
  struct Batch {
    std::vector<msg::LinkKpi> pending;
    std::size_t outstanding = 0;  // expected KPIs not yet added or skipped
    std::size_t members = 0;
    std::uint32_t round = 0;
    std::uint64_t epoch = 0;  // of the first pending KPI: the timer flushes only that one
  };
  struct Out {
    BatchKey key;
    std::uint32_t round = 0;
    std::vector<msg::LinkKpi> kpis;
  };

  // Under the lock: moves the pending KPIs into samples of at most max_entries_ each; `all`
  // false leaves the rest of a sample that would not be full.
  void take_locked(const BatchKey& key, Batch& batch, std::vector<Out>& out, bool all = true);
  // Under the lock: a KPI became pending or a command was resolved; what to send now.
  void settle_locked(const BatchKey& key, Batch& batch, std::vector<Out>& out, bool& arm_timer);
  void send(std::vector<Out> out);
  void flush_due(const BatchKey& key, std::uint64_t epoch);

  Send send_;
  Dispose dispose_;
  Schedule schedule_;
  std::size_t max_entries_;
  Clock::duration bound_;
  mutable std::mutex mutex_;
  std::map<BatchKey, Batch> batches_;
  std::uint64_t next_epoch_ = 1;
};

}  // namespace skylink::netsvc
