// What the service tells an agent, in core terms: the RegistrationStatus and the LinkKpi of
// one segment without their DDS types (dds_translation.hpp converts), so the learner below can
// be tested and reasoned about without a DDS domain.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace skylink::agent {

// msg::REASON_EXPIRED and REASON_INTERNAL_ERROR of status.idl (dds_translation.cpp checks
// that they agree).
inline constexpr std::uint16_t kReasonExpired = 6;
inline constexpr std::uint16_t kReasonInternalError = 7;

// Mirrors msg::RegistrationStatus (status.idl).
struct ServiceStatus {
  bool accepted = false;
  std::uint16_t reason_code = 0;  // msg::REASON_*
  std::string reason;
  std::uint32_t segments = 0;  // echo of what will be flown, valid when accepted
  double v_min_mps = 0.0;
  double v_max_mps = 0.0;
  double v_step_mps = 0.0;
};

// Mirrors msg::LinkKpi (kpi.idl): one finished segment.
struct SegmentKpi {
  std::uint32_t segment_index = 0;
  double x_m = 0.0, y_m = 0.0, z_m = 0.0;  // [m] position at the segment end
  std::int32_t serving_cell = -1;          // cell id at the segment end, -1 none
  double mean_sinr_dB = 0.0;
  double mean_rate_bps = 0.0;
  double rho_d = 0.0;  // [-] fraction of the segment's time disconnected
  std::uint32_t ho_count_segment = 0;
  std::uint32_t ho_count_total = 0;
  double mean_power_W = 0.0;
  double energy_J = 0.0;
  double duration_s = 0.0;
  double distance_m = 0.0;
  double next_v_lo_mps = 0.0;  // [m/s] feasible speeds of the next segment; 0, 0 when done
  double next_v_hi_mps = 0.0;
  bool done = false;
};

// The command an agent sends: the speed of segment `segment_index`, arm `arm` of V.
struct SpeedChoice {
  std::uint32_t segment_index = 0;
  std::size_t arm = 0;
  double speed_mps = 0.0;  // exactly V[arm]
};

}  // namespace skylink::agent
