// LinkKpi and SpeedCommand (DDS) <-> core's SegmentResult and speed set, both directions: the
// service turns a flown segment into a LinkKpi; an agent turns a LinkKpi back into the
// SegmentResult its reward needs and picks the arms of its next command (docs/dds.md,
// "The intended exchange", steps 4 and 5).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "skylink/commandPubSubTypes.h"
#include "skylink/kpiPubSubTypes.h"
#include "skylink/mission/segment_result.hpp"

namespace skylink::dds {

// A commanded speed names an arm of the speed set when it equals that speed within this
// tolerance; the same slack applies to the next_v_lo/hi range of a LinkKpi.
inline constexpr double kSpeedTolerance_mps = 1e-9;

// The feasible speed range of the next segment: the speeds of the first and the last feasible
// arm; {0, 0} when there is no next segment (the mission is done).
struct NextSpeedRange {
  double v_lo_mps = 0.0;
  double v_hi_mps = 0.0;
};

// `feasible_arms` ascending, as Mission::feasible_arms() returns them.
NextSpeedRange next_speed_range(const std::vector<double>& speeds_mps,
                                const std::vector<std::size_t>& feasible_arms);

// The LinkKpi of a flown segment. serving_cell is the cell serving at the segment end (the
// last of segment.serving_cells), msg::NO_CELL when the segment recorded none.
msg::LinkKpi to_dds_kpi(std::uint32_t uav_id, const SegmentResult& segment, double altitude_m,
                        const NextSpeedRange& next);

// The agent's view of a LinkKpi as a SegmentResult, with the arm and the speed it commanded
// for that segment. Carried over: index, speed_mps, duration, distance, energy, mean power,
// rho_D, handovers (segment and total), mean SINR and rate, end position, done;
// disconnected_s = rho_D * duration; serving_cells = {serving_cell} (only the end cell
// travels). Not carried (left 0): entry_speed_mps, start_time_s.
SegmentResult to_core_segment(const msg::LinkKpi& kpi, std::size_t arm, double speed_mps);

// The arm whose speed equals speed_mps within kSpeedTolerance_mps (the nearest one if
// several do); nullopt if none, or if speed_mps is not finite.
std::optional<std::size_t> arm_of_speed(const std::vector<double>& speeds_mps, double speed_mps);

// Arms whose speed lies in [v_lo - tolerance, v_hi + tolerance], ascending: what an agent may
// command after a LinkKpi (next_v_lo_mps, next_v_hi_mps).
std::vector<std::size_t> arms_in_range(const std::vector<double>& speeds_mps, double v_lo_mps,
                                       double v_hi_mps);

msg::SpeedCommand make_speed_command(std::uint32_t uav_id, std::uint32_t segment_index,
                                     double speed_mps);

}  // namespace skylink::dds
