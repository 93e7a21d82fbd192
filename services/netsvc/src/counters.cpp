#include "counters.hpp"

namespace skylink::netsvc {

void Counters::fill(ServiceStats& s) const {
  constexpr auto relaxed = std::memory_order_relaxed;
  s.registrations_received = registrations_received.load(relaxed);
  s.registrations_accepted = registrations_accepted.load(relaxed);
  s.registrations_answered_again = registrations_answered_again.load(relaxed);
  for (std::size_t i = 0; i < kReasonCodes; ++i) {
    s.rejections[i] = rejections[i].load(relaxed);
  }
  s.commands_received = commands_received.load(relaxed);
  s.commands_accepted = commands_accepted.load(relaxed);
  for (std::size_t i = 0; i < kDropReasons; ++i) {
    s.commands_dropped[i] = commands_dropped[i].load(relaxed);
  }
  s.kpis_published = kpis_published.load(relaxed);
  s.commands_replayed = commands_replayed.load(relaxed);
  s.kpis_superseded = kpis_superseded.load(relaxed);
  s.command_batches_received = command_batches_received.load(relaxed);
  s.kpi_batches_published = kpi_batches_published.load(relaxed);
  s.answers_withheld = answers_withheld.load(relaxed);
}

void ChangeNotifier::notify() {
  {
    const std::lock_guard lock(mutex_);
    ++generation_;
  }
  cv_.notify_all();
}

std::uint64_t ChangeNotifier::generation() const {
  const std::lock_guard lock(mutex_);
  return generation_;
}

bool ChangeNotifier::wait_change(std::uint64_t seen, Clock::time_point deadline) const {
  std::unique_lock lock(mutex_);
  return cv_.wait_until(lock, deadline, [&] { return generation_ != seen; });
}

}  // namespace skylink::netsvc
