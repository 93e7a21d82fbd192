// Deadlines in a min-ordered queue, so that expiry costs what is due rather than a scan over
// every record. An entry names a UAV, the generation of what it was pushed for, and a kind
// (the owner's: silence, linger, ...); invalidation is lazy: the owner compares the popped
// generation with the one it holds and skips an entry that no longer applies. Not
// thread-safe: the owner's lock guards it.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <optional>
#include <vector>

namespace skylink::netsvc {

template <class Kind>
class ExpiryQueue {
 public:
  using Clock = std::chrono::steady_clock;

  struct Entry {
    Clock::time_point deadline;
    std::uint32_t uav_id = 0;
    std::uint64_t generation = 0;
    Kind kind{};
  };

  void push(const Entry& entry) {
    heap_.push_back({entry, next_order_++});
    std::push_heap(heap_.begin(), heap_.end(), later);
  }

  // The earliest entry whose deadline is at or before `now`, taken out; nullopt if none is due.
  // Entries with equal deadlines come out in the order they were pushed.
  std::optional<Entry> pop_due(Clock::time_point now) {
    if (heap_.empty() || heap_.front().entry.deadline > now) return std::nullopt;
    std::pop_heap(heap_.begin(), heap_.end(), later);
    const Entry entry = heap_.back().entry;
    heap_.pop_back();
    return entry;
  }

  std::size_t size() const { return heap_.size(); }
  bool empty() const { return heap_.empty(); }
  void clear() { heap_.clear(); }

 private:
  struct Slot {
    Entry entry;
    std::uint64_t order = 0;  // FIFO among equal deadlines
  };
  // std::push_heap keeps the largest first: "later" puts the earliest deadline there.
  static bool later(const Slot& a, const Slot& b) {
    return a.entry.deadline != b.entry.deadline ? a.entry.deadline > b.entry.deadline
                                                : a.order > b.order;
  }

  std::vector<Slot> heap_;
  std::uint64_t next_order_ = 0;
};

}  // namespace skylink::netsvc
