#include "skylink/handover/handover_procedure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "skylink/common/units.hpp"

namespace skylink {

namespace {

// Instants are multiples of the L1 period; a delay that ends on one counts as reached.
constexpr double kInstantSlack_s = 1e-9;
constexpr double kForever_s = std::numeric_limits<double>::infinity();

// The strongest cell of one instant's measurements (non-empty).
std::int32_t strongest_cell(std::span<const CellMeasurement> cells) {
  return std::max_element(cells.begin(), cells.end(),
                          [](const auto& a, const auto& b) { return a.rsrp_mW < b.rsrp_mW; })
      ->cell;
}

}  // namespace

HandoverProcedure::HandoverProcedure(const HandoverConfig& config)
    : config_(config),
      weight_(l3_filter_weight(config.filter_coefficient)),
      l1_per_l3_(
          std::max(1, static_cast<int>(std::lround(config.l3_period_s / config.l1_period_s)))) {}

inline HandoverProcedure::Track& HandoverProcedure::track(std::size_t& from, std::int32_t cell) {
  // tracks_ is sorted by cell, and so are an instant's measurements (MeasurementModel): the
  // search goes on from the last one found, or starts again for a cell out of order.
  if (from < tracks_.size() && tracks_[from].cell > cell) from = 0;
  while (from < tracks_.size() && tracks_[from].cell < cell) ++from;
  if (from == tracks_.size() || tracks_[from].cell != cell) [[unlikely]] {
    add_track(from, cell);
  }
  return tracks_[from];
}

void HandoverProcedure::add_track(std::size_t at, std::int32_t cell) {
  Track fresh;
  fresh.cell = cell;
  fresh.filter = L3Filter(weight_);
  tracks_.insert(tracks_.begin() + static_cast<std::ptrdiff_t>(at), fresh);
}

const HandoverProcedure::Track* HandoverProcedure::find(std::int32_t cell) const {
  for (const Track& t : tracks_) {
    if (t.cell == cell) return &t;
  }
  return nullptr;
}

void HandoverProcedure::step(double t_s, std::span<const CellMeasurement> cells) {
  if (cells.empty()) return;
  if (phase_ == Phase::kIdle) {
    // Initial access: the strongest cell of the first measurement.
    serving_ = strongest_cell(cells);
    phase_ = Phase::kConnected;
  }
  std::size_t from = 0;
  for (const CellMeasurement& m : cells) {
    Track& t = track(from, m.cell);
    t.rsrp_sum_mW += m.rsrp_mW;
    ++t.samples;
    t.last_sinr = m.sinr;
    if (m.cell == serving_) {
      serving_sinr_sum_ += m.sinr;
      ++serving_sinr_samples_;
    }
  }
  if (phase_ == Phase::kPreparing && t_s >= execute_at_s_ - kInstantSlack_s) execute(t_s);
  if (phase_ == Phase::kReestablishing && t_s >= reestablish_at_s_ - kInstantSlack_s) {
    reestablish(t_s, cells);
  }
  // T310 and TTT are timers: they expire at the first instant after them, not at an L3
  // instant; the conditions they time are evaluated at L3 instants.
  if (t310_expired(t_s)) fail(t_s);
  if (++l1_count_ >= l1_per_l3_) {
    l1_count_ = 0;
    l3_instant(t_s);
  } else if (phase_ == Phase::kConnected) {
    trigger_held(t_s);
  }
}

bool HandoverProcedure::t310_expired(double t_s) const {
  return t310_started_s_ >= 0.0 && t_s - t310_started_s_ >= config_.rlf.t310_s - kInstantSlack_s;
}

void HandoverProcedure::l3_instant(double t_s) {
  // Cells not measured during the period drop out of the measurement (and out of A3).
  std::erase_if(tracks_, [](const Track& t) { return t.samples == 0; });
  for (Track& t : tracks_) {
    t.filter.update(mW_to_dBm(t.rsrp_sum_mW / t.samples));
    t.rsrp_sum_mW = 0.0;
    t.samples = 0;
  }
  if (config_.rlf.enabled && phase_ != Phase::kReestablishing && serving_sinr_samples_ > 0) {
    monitor_radio_link(t_s);
  }
  serving_sinr_sum_ = 0.0;
  serving_sinr_samples_ = 0;
  if (phase_ == Phase::kConnected) evaluate_a3(t_s);
}

void HandoverProcedure::monitor_radio_link(double t_s) {
  const double sinr_dB = linear_to_db(serving_sinr_sum_ / serving_sinr_samples_);
  if (sinr_dB < config_.rlf.q_out_dB) {
    ++out_of_sync_;
    in_sync_ = 0;
  } else if (sinr_dB > config_.rlf.q_in_dB) {
    ++in_sync_;
    out_of_sync_ = 0;
  }
  if (t310_started_s_ < 0.0) {
    if (out_of_sync_ >= config_.rlf.n310) t310_started_s_ = t_s;
  } else if (in_sync_ >= config_.rlf.n311) {
    t310_started_s_ = -1.0;
  }
  if (t310_expired(t_s)) fail(t_s);  // a T310 of 0 expires the instant it starts
}

void HandoverProcedure::evaluate_a3(double t_s) {
  const Track* serving = find(serving_);
  if (serving == nullptr) return;
  const double threshold_dBm = serving->filter.value() + config_.a3_offset_dB;
  for (Track& t : tracks_) {
    if (t.cell == serving_) continue;
    if (t.filter.value() - config_.hysteresis_dB > threshold_dBm) {
      if (t.entered_s < 0.0) t.entered_s = t_s;
    } else {
      t.entered_s = -1.0;
    }
  }
  trigger_held(t_s);
}

void HandoverProcedure::trigger_held(double t_s) {
  // The best neighbour whose entering condition (as of the last L3 instant) has held for
  // TTT.
  const Track* target = nullptr;
  for (const Track& t : tracks_) {
    const bool triggered =
        t.entered_s >= 0.0 && t_s - t.entered_s >= config_.time_to_trigger_s - kInstantSlack_s;
    if (triggered && (target == nullptr || t.filter.value() > target->filter.value())) {
      target = &t;
    }
  }
  if (target == nullptr) return;
  target_ = target->cell;
  phase_ = Phase::kPreparing;
  execute_at_s_ = t_s + config_.preparation_s;
  if (config_.preparation_s <= 0.0) execute(t_s);
}

void HandoverProcedure::execute(double t_s) {
  const Track* target = find(target_);
  if (!config_.rlf.enabled && target == nullptr) {
    // Without link monitoring nothing fails: a target no longer measured cancels the handover.
    target_ = -1;
    phase_ = Phase::kConnected;
    clear_a3();
    return;
  }
  const bool target_fails =
      target == nullptr ||
      (config_.rlf.enabled && linear_to_db(target->last_sinr) < config_.rlf.q_out_dB);
  if (target_fails) {
    fail(t_s);
    return;
  }
  if (target_ == previous_cell_ && t_s - last_handover_s_ < config_.ping_pong_s) {
    ++counters_.ping_pongs;
  }
  ++counters_.handovers;
  previous_cell_ = serving_;
  last_handover_s_ = t_s;
  serving_ = target_;
  target_ = -1;
  phase_ = Phase::kConnected;
  // The period's SINR average is the new cell's from here.
  serving_sinr_sum_ = 0.0;
  serving_sinr_samples_ = 0;
  // TS 36.331 5.3.5.4: a handover stops T310.
  t310_started_s_ = -1.0;
  out_of_sync_ = in_sync_ = 0;
  clear_a3();
  interrupt(t_s, t_s + config_.execution_s);
}

bool HandoverProcedure::a3_held() const {
  return std::any_of(tracks_.begin(), tracks_.end(),
                     [](const Track& t) { return t.entered_s >= 0.0; });
}

void HandoverProcedure::fail(double t_s) {
  if (phase_ == Phase::kPreparing || a3_held()) {
    ++counters_.failures;
  } else {
    ++counters_.rlfs;
  }
  serving_ = -1;
  target_ = -1;
  previous_cell_ = -1;  // a ping-pong is a return by handover, not by re-establishment
  phase_ = Phase::kReestablishing;
  reestablish_at_s_ = t_s + config_.rlf.reestablishment_s;
  t310_started_s_ = -1.0;
  out_of_sync_ = in_sync_ = 0;
  clear_a3();
  interrupt(t_s, kForever_s);
}

void HandoverProcedure::reestablish(double t_s, std::span<const CellMeasurement> cells) {
  serving_ = strongest_cell(cells);
  phase_ = Phase::kConnected;
  serving_sinr_sum_ = 0.0;
  serving_sinr_samples_ = 0;
  interruption_end_s_ = t_s;
}

void HandoverProcedure::interrupt(double from_s, double until_s) {
  // A new interruption either follows the last one or extends it (a handover executed
  // while the previous execution still interrupts data).
  if (interruption_end_s_ <= from_s) interruption_start_s_ = from_s;
  interruption_end_s_ = std::max(interruption_end_s_, until_s);
}

void HandoverProcedure::clear_a3() {
  for (Track& t : tracks_) t.entered_s = -1.0;
}

}  // namespace skylink
