#include "skylink/monitor/fleet_view.hpp"

#include <algorithm>

#include "skylink/dds/status_translation.hpp"

namespace skylink::monitor {

double mean_speed_mps(const msg::LinkKpi& kpi) {
  return kpi.duration_s() > 0.0 ? kpi.distance_m() / kpi.duration_s() : 0.0;
}

FleetView::FleetView(FleetViewConfig config) : config_(config) {}

FleetView::Uav* FleetView::find_or_add(std::uint32_t uav_id) {
  if (const auto it = uavs_.find(uav_id); it != uavs_.end()) return &it->second;
  if (uavs_.size() >= config_.max_uavs) {
    ++counters_.untracked;
    return nullptr;
  }
  Uav& uav = uavs_[uav_id];
  uav.view.uav_id = uav_id;
  return &uav;
}

void FleetView::touch(Uav& uav) {
  uav.view.revision = ++revision_;
}

void FleetView::start_mission(Uav& uav) {
  const std::uint32_t id = uav.view.uav_id;
  uav.view = UavView{};
  uav.view.uav_id = id;
}

void FleetView::on_status(const msg::RegistrationStatus& status, bool alive,
                          const dds::WriterGuid& writer_of_sample) {
  const std::lock_guard lock(mutex_);
  ++counters_.statuses;
  const auto known = uavs_.find(status.uav_id());
  // A withdrawal of a status never heard tells nothing.
  Uav* uav =
      alive ? find_or_add(status.uav_id()) : (known == uavs_.end() ? nullptr : &known->second);
  if (uav == nullptr) return;
  const dds::WriterGuid writer = dds::registration_writer_of(status);
  const bool owners_answer = uav->owned && dds::same_writer(uav->owner, writer);
  if (!alive) {
    // The service disposes a finished UAV's status after its linger, and every status when it
    // stops: only a UAV still in the air has been lost.
    if (owners_answer && is_flying(uav->view.state)) {
      if (!uav->view.latest) {
        // Heard of, never seen flying (a monitor that started late): how it ended is unknown.
        forget(status.uav_id());
        return;
      }
      uav->view.state = UavState::lost;
      touch(*uav);
    }
    return;
  }
  if (status.accepted()) {
    // The same answer again (a late-joining reader's replay) changes nothing; an acceptance
    // after a finished mission is the UAV's next mission.
    if (owners_answer && is_flying(uav->view.state)) return;
    // KPIs can overtake their status (two readers): keep what they told.
    const bool kpis_first = !uav->owned && is_flying(uav->view.state) && uav->view.latest;
    if (!kpis_first) {
      start_mission(*uav);
      uav->view.state = UavState::accepted;
    }
    uav->owner = writer;
    uav->service = writer_of_sample;
    uav->owned = true;
    uav->view.segments = status.segments();
    touch(*uav);
    return;
  }
  // A rejection answers one registration writer: someone else's refused registration of the
  // same uav_id (a copy, a squatter) says nothing about the UAV that flies.
  if (uav->owned && !owners_answer && is_flying(uav->view.state)) return;
  if (status.reason_code() == msg::REASON_EXPIRED) {
    uav->view.state = UavState::expired;
  } else {
    if (!owners_answer) start_mission(*uav);
    uav->view.state = UavState::rejected;
    uav->owner = writer;
    uav->owned = true;
  }
  uav->view.reason_code = status.reason_code();
  uav->view.reason = status.reason();
  touch(*uav);
}

UavState FleetView::flying_state(const msg::LinkKpi& kpi) const {
  if (kpi.done()) return UavState::done;
  if (kpi.serving_cell() == msg::NO_CELL || kpi.rho_d() >= config_.disconnected_rho_d) {
    return UavState::disconnected;
  }
  return UavState::connected;
}

void FleetView::on_kpi(const msg::LinkKpi& kpi, const dds::WriterGuid& writer) {
  const std::lock_guard lock(mutex_);
  ++counters_.kpis;
  Uav* uav = find_or_add(kpi.uav_id());
  if (uav == nullptr) return;
  if (uav->owned && uav->view.state != UavState::rejected &&
      !dds::same_participant(uav->service, writer)) {
    ++counters_.foreign_kpis;
    return;
  }
  UavView& view = uav->view;
  if (view.latest) {
    const std::uint32_t last = view.latest->segment_index();
    // A new mission of a finished UAV starts again at segment 0.
    if (!is_flying(view.state) && kpi.segment_index() == 0 && last != 0) {
      start_mission(*uav);
    } else if (kpi.segment_index() <= last) {
      ++counters_.stale_kpis;
      return;
    } else {
      view.kpis_missed += kpi.segment_index() - last - 1;
    }
  }
  view.latest = kpi;
  ++view.kpis_heard;
  view.disconnected_s += kpi.rho_d() * kpi.duration_s();
  // An expired or lost UAV stays so; a late KPI still shows where it was.
  if (is_flying(view.state) || view.state == UavState::done) view.state = flying_state(kpi);
  SegmentPoint point;
  point.segment_index = kpi.segment_index();
  point.mean_sinr_dB = static_cast<float>(kpi.mean_sinr_dB());
  point.mean_rate_bps = static_cast<float>(kpi.mean_rate_bps());
  point.rho_d = static_cast<float>(kpi.rho_d());
  point.mean_speed_mps = static_cast<float>(mean_speed_mps(kpi));
  point.ho_count_total = kpi.ho_count_total();
  if (config_.history_segments > 0) {
    if (view.history.size() >= config_.history_segments) view.history.erase(view.history.begin());
    view.history.push_back(point);
  }
  touch(*uav);
}

void FleetView::count_commands(std::size_t n) {
  const std::lock_guard lock(mutex_);
  counters_.commands += n;
}

void FleetView::forget(std::uint32_t uav_id) {
  uavs_.erase(uav_id);
  removals_.emplace_back(++revision_, uav_id);
  if (removals_.size() > kRemovalsKept) {
    removals_floor_ = removals_.front().first;
    removals_.pop_front();
  }
}

void FleetView::count_batch(std::uint64_t& counter) {
  const std::lock_guard lock(mutex_);
  ++counter;
}

std::optional<UavView> FleetView::uav(std::uint32_t uav_id) const {
  const std::lock_guard lock(mutex_);
  const auto it = uavs_.find(uav_id);
  if (it == uavs_.end()) return std::nullopt;
  return it->second.view;
}

std::vector<UavView> FleetView::uavs() const {
  std::vector<UavView> out;
  {
    const std::lock_guard lock(mutex_);
    out.reserve(uavs_.size());
    for (const auto& [id, uav] : uavs_) out.push_back(uav.view);
  }
  std::sort(out.begin(), out.end(),
            [](const UavView& a, const UavView& b) { return a.uav_id < b.uav_id; });
  return out;
}

FleetDelta FleetView::delta_since(std::uint64_t revision) const {
  FleetDelta delta;
  {
    const std::lock_guard lock(mutex_);
    delta.revision = revision_;
    delta.full = revision == 0 || revision < removals_floor_ || revision > revision_;
    const std::uint64_t from = delta.full ? 0 : revision;
    delta.dots.reserve(delta.full ? uavs_.size() : 0);
    for (const auto& [id, uav] : uavs_) {
      if (uav.view.revision <= from) continue;
      UavDot dot;
      dot.uav_id = id;
      dot.state = uav.view.state;
      if (uav.view.latest) {
        dot.positioned = true;
        dot.x_m = static_cast<float>(uav.view.latest->x_m());
        dot.y_m = static_cast<float>(uav.view.latest->y_m());
      }
      delta.dots.push_back(dot);
    }
    if (!delta.full) {
      for (auto it = removals_.rbegin(); it != removals_.rend() && it->first > from; ++it) {
        delta.removed.push_back(it->second);
      }
    }
  }
  std::sort(delta.dots.begin(), delta.dots.end(),
            [](const UavDot& a, const UavDot& b) { return a.uav_id < b.uav_id; });
  return delta;
}

StateCounts FleetView::state_counts() const {
  StateCounts counts{};
  const std::lock_guard lock(mutex_);
  for (const auto& [id, uav] : uavs_) ++counts[static_cast<std::size_t>(uav.view.state)];
  return counts;
}

FleetCounters FleetView::counters() const {
  const std::lock_guard lock(mutex_);
  return counters_;
}

}  // namespace skylink::monitor
