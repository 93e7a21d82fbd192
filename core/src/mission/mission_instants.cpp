// A segment under the a3 handover model (docs/model.md Section 10): the link is sampled in
// time, at the measurement instants t_k = k T_L1 of the mission clock, and each instant's
// data link holds until the next one (or the segment's end).
#include <algorithm>
#include <cmath>

#include "skylink/mission/mission.hpp"

namespace skylink {

namespace {

// An instant within this much of the segment's end belongs to the next segment.
constexpr double kTimeSlack_s = 1e-9;

}  // namespace

void Mission::walk_instants(const SpeedProfile& profile, double start_m, double end_m,
                            SegmentResult& r, LinkSampler& sampler, const SampleSink& sink) {
  A3Link& link = *a3_;
  const double period_s = link.l1_period_s();
  const auto& ids = *cell_ids_;
  const HandoverCounters before = link.procedure().counters();
  const double segment_end_s = time_s_ + r.duration_s;
  const double spacing_m = plan_.sample_spacing_m;
  // The path's last sample: the last k with k spacing below its length (as walk_samples()).
  const auto last_sample = static_cast<std::size_t>(std::max(
      0.0, std::ceil((plan_.trajectory->length_m() - kPositionSlack_m) / spacing_m) - 1.0));
  Point2 sample_xy;
  bool have_sample_xy = false;
  double sinr_time = 0.0, rate_time = 0.0;
  double t = time_s_;
  while (t < segment_end_s - kTimeSlack_s) {
    double instant_s = static_cast<double>(next_instant_) * period_s;
    while (instant_s <= t + kTimeSlack_s) {
      const double into_s = instant_s - time_s_;
      const double s_m = std::min(end_m, start_m + profile.distance_at_time_m(into_s));
      const double speed_mps = profile.speed_at_time_mps(into_s);
      // The path sample the UAV is in: sample k holds from k spacing to (k + 1) spacing.
      const auto sample =
          std::min(static_cast<std::size_t>((s_m + kPositionSlack_m) / spacing_m), last_sample);
      if (sample != instant_sample_ || !have_sample_xy) {
        sample_xy = plan_.trajectory->position_at(static_cast<double>(sample) * spacing_m);
        instant_sample_ = sample;
        have_sample_xy = true;
      }
      state_ = link.step(instant_s, s_m, speed_mps, sample,
                         {sample_xy.x_m, sample_xy.y_m, plan_.altitude_m}, sampler);
      const std::int32_t cell_id =
          state_.serving >= 0 ? ids[static_cast<std::size_t>(state_.serving)] : -1;
      if (state_.serving >= 0 && (r.serving_cells.empty() || r.serving_cells.back() != cell_id)) {
        r.serving_cells.push_back(cell_id);
      }
      if (sink) {
        const Point2 xy = plan_.trajectory->position_at(s_m);
        sink({instant_s, xy.x_m, xy.y_m, speed_mps, cell_id, state_.sinr_dB, state_.rate_bps,
              state_.disconnected});
      }
      instant_s = static_cast<double>(++next_instant_) * period_s;
    }
    const double until_s = std::min(segment_end_s, instant_s);
    const double dt_s = until_s - t;
    // No data flows while the procedure interrupts it (execution, re-establishment).
    const HandoverProcedure& procedure = link.procedure();
    const double cut_s = procedure.interruption_start_s() <= t + kTimeSlack_s
                             ? std::clamp(procedure.interruption_end_s() - t, 0.0, dt_s)
                             : 0.0;
    r.interruption_s += cut_s;
    r.disconnected_s += state_.disconnected ? dt_s : cut_s;
    sinr_time += state_.sinr_dB * dt_s;
    rate_time += state_.rate_bps * (dt_s - cut_s);
    t = until_s;
  }
  const HandoverCounters& after = link.procedure().counters();
  r.ho_count = after.handovers - before.handovers;
  r.ho_failures = after.failures - before.failures;
  r.rlf_count = after.rlfs - before.rlfs;
  r.ping_pongs = after.ping_pongs - before.ping_pongs;
  r.mean_sinr_dB = sinr_time / r.duration_s;
  r.mean_rate_bps = rate_time / r.duration_s;
}

}  // namespace skylink
