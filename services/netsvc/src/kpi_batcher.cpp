#include "kpi_batcher.hpp"

#include <utility>

namespace skylink::netsvc {

KpiBatcher::KpiBatcher(Send send, Dispose dispose, std::size_t max_entries, Clock::duration bound)
    : send_(std::move(send)),
      dispose_(std::move(dispose)),
      max_entries_(max_entries == 0 ? 1 : max_entries),
      bound_(bound) {}

void KpiBatcher::take_locked(const BatchKey& key, Batch& batch, std::vector<Out>& out, bool all) {
  while (!batch.pending.empty() && (all || batch.pending.size() >= max_entries_)) {
    Out sample{key, ++batch.round, {}};
    if (batch.pending.size() <= max_entries_) {
      sample.kpis.swap(batch.pending);
    } else {
      const auto end = batch.pending.begin() + static_cast<std::ptrdiff_t>(max_entries_);
      sample.kpis.assign(std::make_move_iterator(batch.pending.begin()),
                         std::make_move_iterator(end));
      batch.pending.erase(batch.pending.begin(), end);
    }
    out.push_back(std::move(sample));
  }
  if (batch.pending.empty()) batch.epoch = 0;
}

void KpiBatcher::settle_locked(const BatchKey& key, Batch& batch, std::vector<Out>& out,
                               bool& arm_timer) {
  // The round is complete, or nobody would flush it later: everything goes. Else only full
  // samples, and the rest waits for the round or the bound.
  const bool all = batch.outstanding == 0 || !schedule_;
  take_locked(key, batch, out, all);
  if (!batch.pending.empty() && batch.epoch == 0) {
    batch.epoch = next_epoch_++;
    arm_timer = true;
  }
}

void KpiBatcher::send(std::vector<Out> out) {
  for (Out& sample : out) send_(sample.key, sample.round, std::move(sample.kpis));
}

void KpiBatcher::expect(const BatchKey& batch, std::size_t commands) {
  if (commands == 0) return;
  const std::lock_guard lock(mutex_);
  batches_[batch].outstanding += commands;
}

void KpiBatcher::add(const BatchKey& key, msg::LinkKpi kpi, bool joins) {
  std::vector<Out> out;
  bool arm_timer = false;
  std::uint64_t epoch = 0;
  {
    const std::lock_guard lock(mutex_);
    Batch& batch = batches_[key];
    if (joins) ++batch.members;
    // A KPI nobody announced (a command on the per-UAV topic, or one accepted before the
    // batch was forgotten) is sent all the same.
    if (batch.outstanding > 0) --batch.outstanding;
    batch.pending.push_back(std::move(kpi));
    settle_locked(key, batch, out, arm_timer);
    epoch = batch.epoch;
  }
  send(std::move(out));
  if (arm_timer &&
      !schedule_(Clock::now() + bound_, [this, key, epoch] { flush_due(key, epoch); })) {
    flush_due(key, epoch);
  }
}

void KpiBatcher::skip(const BatchKey& key) {
  std::vector<Out> out;
  {
    const std::lock_guard lock(mutex_);
    const auto it = batches_.find(key);
    if (it == batches_.end()) return;
    Batch& batch = it->second;
    if (batch.outstanding > 0) --batch.outstanding;
    // The timer of its pending KPIs is armed already; a completed round goes now.
    if (batch.outstanding == 0) take_locked(key, batch, out);
  }
  send(std::move(out));
}

void KpiBatcher::leave(const BatchKey& key) {
  std::vector<Out> out;
  bool last = false;
  {
    const std::lock_guard lock(mutex_);
    const auto it = batches_.find(key);
    if (it == batches_.end()) return;
    Batch& batch = it->second;
    if (batch.members > 0) --batch.members;
    if (batch.members == 0) {
      take_locked(key, batch, out);
      batches_.erase(it);
      last = true;
    }
  }
  send(std::move(out));
  if (last) dispose_(key);
}

void KpiBatcher::flush_due(const BatchKey& key, std::uint64_t epoch) {
  std::vector<Out> out;
  {
    const std::lock_guard lock(mutex_);
    const auto it = batches_.find(key);
    if (it == batches_.end() || it->second.epoch != epoch) return;  // flushed since
    take_locked(key, it->second, out);
  }
  send(std::move(out));
}

void KpiBatcher::flush_all() {
  std::vector<Out> out;
  {
    const std::lock_guard lock(mutex_);
    for (auto& [key, batch] : batches_) take_locked(key, batch, out);
  }
  send(std::move(out));
}

}  // namespace skylink::netsvc
