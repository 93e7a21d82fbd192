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

// What an agent knows of a segment that its LinkKpi does not carry: the arm and speed it
// commanded, and where its mission stood when the segment began.
struct CommandedSegment {
  std::size_t arm = 0;
  double speed_mps = 0.0;        // [m/s] V[arm]
  double entry_speed_mps = 0.0;  // [m/s] the previous segment's speed (V_min for segment 0)
  double start_time_s = 0.0;     // [s] mission time at the segment start
};

// The agent's view of a LinkKpi as a SegmentResult: the one translation KPI -> core of the
// agent side. Carried over: index, duration, distance, energy, mean power, rho_D, handovers
// (segment and total), the a3 model's handover failures, radio link failures, ping-pongs and
// interruption time, mean SINR and rate, end position, done; from `commanded`: arm, speed,
// entry speed, start time. Rebuilt: disconnected_s = rho_D * duration (the KPI carries rho_D,
// not T_D; may differ from the service's own sum in the last bit), serving_cells =
// {serving_cell} (only the end cell travels; empty for NO_CELL).
SegmentResult to_core_segment(const msg::LinkKpi& kpi, const CommandedSegment& commanded);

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
