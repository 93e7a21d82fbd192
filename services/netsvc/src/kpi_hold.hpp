// KPIs held for discovery. The KPI is VOLATILE: a sample written before the link_kpi writer
// has matched the agent's reader never reaches it, and matching is not symmetric (the agent
// may see the service's writer before the writer sees its reader). So a flown segment whose
// agent participant has no matched reader yet is held here, and its UAV stays in flight (its
// ticket is not completed), until that participant's first reader matches (release), or its
// deadline passes (release_due: the KPI then goes out regardless), or the service stops
// (close). Thread-safe; a segment whose reader is matched costs no lock of the hold.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <unordered_map>
#include <vector>

#include "expiry_queue.hpp"
#include "fleet_publisher.hpp"
#include "fleet_store.hpp"

namespace skylink::netsvc {

class KpiHold {
 public:
  using Clock = std::chrono::steady_clock;

  struct Held {
    SegmentTicket ticket;
    FlownSegment flown;
  };

  // `publisher` says whether a participant's link_kpi reader is matched.
  explicit KpiHold(const FleetPublisher& publisher) : publisher_(publisher) {}

  // Holds the segment (moving from `flown`) until `deadline` if the ticket owner's
  // participant has no matched reader yet and the hold is open; true if held. Otherwise
  // `flown` is untouched and the caller completes the segment.
  bool hold(const SegmentTicket& ticket, FlownSegment& flown, Clock::time_point deadline);

  // The segments held for that participant (its first reader matched), those of batched
  // UAVs (`batched`, the link_kpi_batch reader) or of the others (the link_kpi reader).
  std::vector<Held> release(const dds::WriterGuid& participant, bool batched);
  // The segments whose deadline is at or before `now`, in deadline order.
  std::vector<Held> release_due(Clock::time_point now);
  // Every held segment; nothing is held from now on, until open().
  std::vector<Held> close();
  void open();

  std::size_t size() const { return size_.load(); }

 private:
  enum class Kind : std::uint8_t { deadline };
  struct Entry {
    Held held;
    std::uint64_t generation = 0;
  };

  const FleetPublisher& publisher_;
  mutable std::mutex mutex_;
  bool open_ = true;
  std::unordered_map<std::uint32_t, Entry> held_;  // by uav_id: one segment in flight per UAV
  ExpiryQueue<Kind> deadlines_;
  std::uint64_t next_generation_ = 1;
  std::atomic<std::size_t> size_{0};
};

}  // namespace skylink::netsvc
