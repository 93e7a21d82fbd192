// A flown mission as the learner saw it: every segment with its reward and nbar_H, and the
// mission summary (paper Section V: T_tr, P, T_D, R_H).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "skylink/mission/segment_result.hpp"

namespace skylink {

struct MissionSummary {
  std::size_t segments = 0;
  double distance_m = 0.0;
  double travel_time_s = 0.0;  // T_tr
  double energy_J = 0.0;
  double mean_power_W = 0.0;    // energy / T_tr
  double disconnected_s = 0.0;  // T_D
  std::uint32_t handovers = 0;
  double ho_rate_per_s = 0.0;  // R_H
  double ho_rate_per_km = 0.0;
  double mean_speed_mps = 0.0;  // distance / T_tr
  // The a3 handover model's events (docs/model.md Section 10); 0 with the ideal model.
  std::uint32_t ho_failures = 0;
  std::uint32_t rlfs = 0;
  std::uint32_t ping_pongs = 0;
  double interruption_s = 0.0;
};

// The a3 model's totals of a mission, summed over its segments.
struct HandoverEventTotals {
  std::uint32_t ho_failures = 0;
  std::uint32_t rlfs = 0;
  std::uint32_t ping_pongs = 0;
  double interruption_s = 0.0;
  void add(const SegmentResult& s) {
    ho_failures += s.ho_failures;
    rlfs += s.rlf_count;
    ping_pongs += s.ping_pongs;
    interruption_s += s.interruption_s;
  }
};

// The summary of a mission from its totals: the ratios above, 0 where the divisor is 0.
MissionSummary make_summary(std::size_t segments, double distance_m, double travel_time_s,
                            double energy_J, double disconnected_s, std::uint32_t handovers,
                            const HandoverEventTotals& events = {});

struct MissionRun {
  std::string policy;
  std::uint64_t seed = 0;
  std::vector<SegmentResult> segments;
  std::vector<double> rewards;         // r_v(t) of each segment
  std::vector<double> mean_handovers;  // nbar_H(t) of each segment
  std::vector<SampleRecord> samples;   // only when asked for
  MissionSummary summary;
};

}  // namespace skylink
