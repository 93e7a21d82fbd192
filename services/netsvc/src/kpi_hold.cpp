#include "kpi_hold.hpp"

#include "skylink/netsvc/loggers.hpp"

namespace skylink::netsvc {

bool KpiHold::hold(const SegmentTicket& ticket, FlownSegment& flown, Clock::time_point deadline) {
  const bool batched = ticket.batch.batched();
  // The common case: no lock here.
  if (publisher_.kpi_reader_of(ticket.owner, batched)) return false;
  {
    // Asked again under the lock: release() runs under it after the match was recorded, so a
    // segment cannot be held after the release that was meant for it.
    const std::lock_guard lock(mutex_);
    if (!open_ || publisher_.kpi_reader_of(ticket.owner, batched)) return false;
    const std::uint64_t generation = next_generation_++;
    held_[ticket.uav_id] = Entry{Held{ticket, std::move(flown)}, generation};
    deadlines_.push({deadline, ticket.uav_id, generation, Kind::deadline});
    size_.store(held_.size());
  }
  logger(kRegistryLog)
      ->info("uav={} seg={}: KPI held until the agent's {} reader is matched", ticket.uav_id,
             ticket.segment_index, batched ? "link_kpi_batch" : "link_kpi");
  return true;
}

std::vector<KpiHold::Held> KpiHold::release(const dds::WriterGuid& participant, bool batched) {
  std::vector<Held> released;
  const std::lock_guard lock(mutex_);
  for (auto it = held_.begin(); it != held_.end();) {
    const SegmentTicket& ticket = it->second.held.ticket;
    if (!dds::same_participant(ticket.owner, participant) || ticket.batch.batched() != batched) {
      ++it;
      continue;
    }
    released.push_back(std::move(it->second.held));
    it = held_.erase(it);  // its deadline entry is left to lapse
  }
  size_.store(held_.size());
  return released;
}

std::vector<KpiHold::Held> KpiHold::release_due(Clock::time_point now) {
  std::vector<Held> released;
  const std::lock_guard lock(mutex_);
  while (const auto entry = deadlines_.pop_due(now)) {
    const auto it = held_.find(entry->uav_id);
    if (it == held_.end() || it->second.generation != entry->generation) continue;
    released.push_back(std::move(it->second.held));
    held_.erase(it);
  }
  size_.store(held_.size());
  return released;
}

std::vector<KpiHold::Held> KpiHold::close() {
  std::vector<Held> released;
  const std::lock_guard lock(mutex_);
  open_ = false;
  released.reserve(held_.size());
  for (auto& [id, entry] : held_) released.push_back(std::move(entry.held));
  held_.clear();
  deadlines_.clear();
  size_.store(0);
  return released;
}

void KpiHold::open() {
  const std::lock_guard lock(mutex_);
  open_ = true;
}

}  // namespace skylink::netsvc
