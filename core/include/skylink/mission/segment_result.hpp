// What one segment of a mission measured (paper Algorithm 1, "measure rho_D, n_HO, P_u"),
// and one link sample along it.
#pragma once

#include <cstdint>
#include <vector>

#include "skylink/mobility/trajectory.hpp"

namespace skylink {

struct SegmentResult {
  std::size_t index = 0;
  std::size_t arm = 0;           // index of the chosen speed in V
  double entry_speed_mps = 0.0;  // speed when the segment starts
  double speed_mps = 0.0;        // the chosen speed V(t), reached after the ramp
  double start_time_s = 0.0;     // mission time at the segment start
  double duration_s = 0.0;
  double distance_m = 0.0;
  double energy_J = 0.0;      // integral of P(v(t)) dt over the segment
  double mean_power_W = 0.0;  // P_u(t) = energy / duration
  double disconnected_s = 0.0;
  double rho_d = 0.0;          // rho_D(t): fraction of the segment's time disconnected
  std::uint32_t ho_count = 0;  // n_HO(t): serving-cell changes inside the segment
  std::uint32_t ho_total = 0;  // since the mission start
  // The a3 handover model's events (docs/model.md Section 10); 0 with the ideal model.
  std::uint32_t ho_failures = 0;            // handover failures inside the segment
  std::uint32_t rlf_count = 0;              // radio link failures outside a handover
  std::uint32_t ping_pongs = 0;             // handovers back to the previous cell within T_pp
  double interruption_s = 0.0;              // no data: handover execution and re-establishment
  double mean_sinr_dB = 0.0;                // time average of the mean SINR in dB
  double mean_rate_bps = 0.0;               // time average of the ergodic rate
  std::vector<std::int32_t> serving_cells;  // cell ids in the order they served
  Point2 end_position;
  bool done = false;  // the last segment
};

struct SampleRecord {
  double t_s = 0.0;
  double x_m = 0.0;
  double y_m = 0.0;
  double speed_mps = 0.0;
  std::int32_t serving_cell = 0;  // cell id
  double sinr_dB = 0.0;
  double rate_bps = 0.0;
  bool disconnected = false;
};

}  // namespace skylink
