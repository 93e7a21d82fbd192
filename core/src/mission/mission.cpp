#include "skylink/mission/mission.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "skylink/mobility/speed_profile.hpp"

namespace skylink {

Mission::Mission(MissionPlan plan, RotaryWingPower power,
                 std::shared_ptr<const std::vector<std::int32_t>> cell_ids,
                 std::optional<A3Link> a3)
    : plan_(std::move(plan)),
      power_(std::move(power)),
      cell_ids_(std::move(cell_ids)),
      speed_mps_(plan_.initial_speed_mps),
      a3_(std::move(a3)) {}

std::vector<std::size_t> Mission::feasible_arms() const {
  if (done()) return {};
  return skylink::feasible_arms(plan_.speeds_mps, speed_mps_, plan_.a_max_mps2,
                                plan_.segment_length_m());
}

SegmentResult Mission::fly_segment(std::size_t arm, LinkSampler& sampler, const SampleSink& sink) {
  if (done()) throw std::invalid_argument("mission: all segments are flown");
  if (arm >= plan_.speeds_mps.size()) {
    throw std::invalid_argument("mission: arm " + std::to_string(arm) + " out of range [0, " +
                                std::to_string(plan_.speeds_mps.size() - 1) + "]");
  }
  const double start_m = plan_.segment_start_m(next_segment_);
  const double end_m = plan_.segment_start_m(next_segment_ + 1);
  const double length_m = end_m - start_m;
  const double v1 = plan_.speeds_mps[arm];
  if (!is_reachable(speed_mps_, v1, plan_.a_max_mps2, length_m)) {
    throw std::invalid_argument("mission: speed " + std::to_string(v1) +
                                " m/s not reachable from " + std::to_string(speed_mps_) +
                                " m/s within " + std::to_string(length_m) + " m at a_max");
  }
  const SpeedProfile profile = SpeedProfile::make(speed_mps_, v1, plan_.a_max_mps2, length_m);

  SegmentResult r;
  r.index = next_segment_;
  r.arm = arm;
  r.entry_speed_mps = speed_mps_;
  r.speed_mps = v1;
  r.start_time_s = time_s_;
  r.distance_m = length_m;
  r.duration_s = profile.duration_s();
  r.energy_J = profile.energy_J(power_);
  r.mean_power_W = r.energy_J / r.duration_s;

  if (a3_) {
    walk_instants(profile, start_m, end_m, r, sampler, sink);
  } else {
    walk_samples(profile, start_m, end_m, r, sampler, sink);
  }
  r.rho_d = r.disconnected_s / r.duration_s;
  r.end_position = plan_.trajectory->position_at(end_m);

  handovers_ += r.ho_count;
  r.ho_total = handovers_;
  time_s_ += r.duration_s;
  distance_m_ += r.distance_m;
  energy_J_ += r.energy_J;
  disconnected_s_ += r.disconnected_s;
  events_.add(r);
  speed_mps_ = v1;
  ++next_segment_;
  r.done = done();
  return r;
}

void Mission::walk_samples(const SpeedProfile& profile, double start_m, double end_m,
                           SegmentResult& r, LinkSampler& sampler, const SampleSink& sink) {
  // The path samples: sample k at arc length k * spacing holds its link state until the
  // next sample. Each sample is evaluated once, in order, in the segment that contains it.
  const double spacing_m = plan_.sample_spacing_m;
  const auto& ids = *cell_ids_;
  double sinr_time = 0.0, rate_time = 0.0;
  double pos_m = start_m;
  while (pos_m < end_m - kPositionSlack_m) {
    while (static_cast<double>(next_sample_) * spacing_m <= pos_m + kPositionSlack_m) {
      const double s_m = static_cast<double>(next_sample_) * spacing_m;
      const Point2 xy = plan_.trajectory->position_at(s_m);
      const LinkState next =
          sampler.sample(next_sample_, {xy.x_m, xy.y_m, plan_.altitude_m}, state_.serving);
      if (state_.serving >= 0 && next.serving != state_.serving) ++r.ho_count;
      if (r.serving_cells.empty() ||
          r.serving_cells.back() != ids[static_cast<std::size_t>(next.serving)]) {
        r.serving_cells.push_back(ids[static_cast<std::size_t>(next.serving)]);
      }
      state_ = next;
      if (sink) {
        const double t_s = time_s_ + profile.time_at_distance_s(s_m - start_m);
        sink({t_s, xy.x_m, xy.y_m, profile.speed_at_distance_mps(s_m - start_m),
              ids[static_cast<std::size_t>(next.serving)], next.sinr_dB, next.rate_bps,
              next.disconnected});
      }
      ++next_sample_;
    }
    const double until_m = std::min(end_m, static_cast<double>(next_sample_) * spacing_m);
    const double dt_s =
        profile.time_at_distance_s(until_m - start_m) - profile.time_at_distance_s(pos_m - start_m);
    if (state_.disconnected) r.disconnected_s += dt_s;
    sinr_time += state_.sinr_dB * dt_s;
    rate_time += state_.rate_bps * dt_s;
    pos_m = until_m;
  }
  r.mean_sinr_dB = sinr_time / r.duration_s;
  r.mean_rate_bps = rate_time / r.duration_s;
}

MissionSummary Mission::summary() const {
  return make_summary(next_segment_, distance_m_, time_s_, energy_J_, disconnected_s_, handovers_,
                      events_);
}

}  // namespace skylink
