#include "skylink/dds/kpi_translation.hpp"

#include <cmath>

namespace skylink::dds {

NextSpeedRange next_speed_range(const std::vector<double>& speeds_mps,
                                const std::vector<std::size_t>& feasible_arms) {
  if (feasible_arms.empty()) return {};
  return {speeds_mps.at(feasible_arms.front()), speeds_mps.at(feasible_arms.back())};
}

msg::LinkKpi to_dds_kpi(std::uint32_t uav_id, const SegmentResult& segment, double altitude_m,
                        const NextSpeedRange& next) {
  msg::LinkKpi kpi;
  kpi.uav_id(uav_id);
  kpi.segment_index(static_cast<std::uint32_t>(segment.index));
  kpi.x_m(segment.end_position.x_m);
  kpi.y_m(segment.end_position.y_m);
  kpi.z_m(altitude_m);
  kpi.serving_cell(segment.serving_cells.empty() ? msg::NO_CELL : segment.serving_cells.back());
  kpi.mean_sinr_dB(segment.mean_sinr_dB);
  kpi.mean_rate_bps(segment.mean_rate_bps);
  kpi.rho_d(segment.rho_d);
  kpi.ho_count_segment(segment.ho_count);
  kpi.ho_count_total(segment.ho_total);
  kpi.ho_failures_segment(segment.ho_failures);
  kpi.rlf_count_segment(segment.rlf_count);
  kpi.ping_pongs_segment(segment.ping_pongs);
  kpi.interruption_s(segment.interruption_s);
  kpi.mean_power_W(segment.mean_power_W);
  kpi.energy_J(segment.energy_J);
  kpi.duration_s(segment.duration_s);
  kpi.distance_m(segment.distance_m);
  kpi.next_v_lo_mps(next.v_lo_mps);
  kpi.next_v_hi_mps(next.v_hi_mps);
  kpi.done(segment.done);
  return kpi;
}

SegmentResult to_core_segment(const msg::LinkKpi& kpi, const CommandedSegment& commanded) {
  SegmentResult segment;
  segment.index = kpi.segment_index();
  segment.arm = commanded.arm;
  segment.entry_speed_mps = commanded.entry_speed_mps;
  segment.speed_mps = commanded.speed_mps;
  segment.start_time_s = commanded.start_time_s;
  segment.duration_s = kpi.duration_s();
  segment.distance_m = kpi.distance_m();
  segment.energy_J = kpi.energy_J();
  segment.mean_power_W = kpi.mean_power_W();
  segment.rho_d = kpi.rho_d();
  segment.disconnected_s = kpi.rho_d() * kpi.duration_s();
  segment.ho_count = kpi.ho_count_segment();
  segment.ho_total = kpi.ho_count_total();
  segment.ho_failures = kpi.ho_failures_segment();
  segment.rlf_count = kpi.rlf_count_segment();
  segment.ping_pongs = kpi.ping_pongs_segment();
  segment.interruption_s = kpi.interruption_s();
  segment.mean_sinr_dB = kpi.mean_sinr_dB();
  segment.mean_rate_bps = kpi.mean_rate_bps();
  // NO_CELL: no cell served in the segment (the a3 model re-establishing after a radio link
  // failure), which core records as no serving cell, not as a cell id.
  if (kpi.serving_cell() != msg::NO_CELL) segment.serving_cells = {kpi.serving_cell()};
  segment.end_position = {kpi.x_m(), kpi.y_m()};
  segment.done = kpi.done();
  return segment;
}

std::optional<std::size_t> arm_of_speed(const std::vector<double>& speeds_mps, double speed_mps) {
  if (!std::isfinite(speed_mps)) return std::nullopt;
  std::optional<std::size_t> best;
  double best_gap_mps = kSpeedTolerance_mps;
  for (std::size_t k = 0; k < speeds_mps.size(); ++k) {
    const double gap_mps = std::abs(speeds_mps[k] - speed_mps);
    if (gap_mps <= best_gap_mps) {
      best = k;
      best_gap_mps = gap_mps;
    }
  }
  return best;
}

std::vector<std::size_t> arms_in_range(const std::vector<double>& speeds_mps, double v_lo_mps,
                                       double v_hi_mps) {
  std::vector<std::size_t> arms;
  for (std::size_t k = 0; k < speeds_mps.size(); ++k) {
    if (speeds_mps[k] >= v_lo_mps - kSpeedTolerance_mps &&
        speeds_mps[k] <= v_hi_mps + kSpeedTolerance_mps) {
      arms.push_back(k);
    }
  }
  return arms;
}

msg::SpeedCommand make_speed_command(std::uint32_t uav_id, std::uint32_t segment_index,
                                     double speed_mps) {
  msg::SpeedCommand command;
  command.uav_id(uav_id);
  command.segment_index(segment_index);
  command.speed_mps(speed_mps);
  return command;
}

}  // namespace skylink::dds
