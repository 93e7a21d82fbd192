#include "skylink/handover/measurement_model.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "skylink/common/units.hpp"

namespace skylink {

MeasurementModel::MeasurementModel(std::shared_ptr<const MeasurementContext> context,
                                   std::uint64_t seed)
    : context_(std::move(context)), rng_(seed) {}

MeasurementModel::Link* MeasurementModel::find_link(std::int32_t cell) {
  for (Link& l : links_) {
    if (l.cell == cell) return &l;
  }
  return nullptr;
}

void MeasurementModel::evaluate_candidates(const Position3& p, const LinkState& strongest,
                                           std::int32_t serving) {
  if (context_->neighbours) {
    const auto tile = context_->neighbours->cells_at(p.x_m, p.y_m);
    candidates_.assign(tile.begin(), tile.end());
  } else {
    candidates_.resize(context_->link->cell_count());
    std::iota(candidates_.begin(), candidates_.end(), 0);
  }
  for (const std::int32_t extra : {strongest.serving, serving}) {
    if (extra >= 0 &&
        std::find(candidates_.begin(), candidates_.end(), extra) == candidates_.end()) {
      candidates_.push_back(extra);
    }
  }
  const std::size_t n = candidates_.size();
  los_mW_.resize(n);
  nlos_mW_.resize(n);
  los_probability_.resize(n);
  mean_mW_.resize(n);
  context_->link->state_powers_mW(p, candidates_.data(), n, los_mW_.data(), nlos_mW_.data(),
                                  los_probability_.data());
  for (std::size_t k = 0; k < n; ++k) {
    // As mean_powers_mW(): the ideal model's association quantity.
    mean_mW_[k] = mean_over_los_state(los_probability_[k], los_mW_[k], nlos_mW_[k]);
  }
}

void MeasurementModel::measure(std::size_t sample, const Position3& sample_p, double path_m,
                               double speed_mps, const LinkState& strongest, std::int32_t serving,
                               std::vector<CellMeasurement>& out) {
  const MeasurementContext& ctx = *context_;
  const HandoverConfig& config = ctx.config;
  const bool serving_known = serving < 0 || std::find(candidates_.begin(), candidates_.end(),
                                                      serving) != candidates_.end();
  if (sample != sample_ || !serving_known) {
    evaluate_candidates(sample_p, strongest, serving);
    sample_ = sample;
  }
  const std::size_t n = candidates_.size();
  std::size_t strongest_k = n;
  for (std::size_t k = 0; k < n; ++k) {
    if (candidates_[k] == strongest.serving) strongest_k = k;
  }

  // The serving cell first, then the strongest others by mean power (ties: lower index).
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), std::size_t{0});
  auto rank = [&](std::size_t a, std::size_t b) {
    const bool sa = candidates_[a] == serving, sb = candidates_[b] == serving;
    if (sa != sb) return sa;
    return mean_mW_[a] > mean_mW_[b] ||
           (mean_mW_[a] == mean_mW_[b] && candidates_[a] < candidates_[b]);
  };
  const std::size_t measured =
      std::min(n, static_cast<std::size_t>(config.measured_cells) + (serving >= 0 ? 1 : 0));
  std::partial_sort(order_.begin(), order_.begin() + static_cast<std::ptrdiff_t>(measured),
                    order_.end(), rank);
  order_.resize(measured);
  std::sort(order_.begin(), order_.end(),
            [&](std::size_t a, std::size_t b) { return candidates_[a] < candidates_[b]; });

  // Mean power of the cells not measured, plus noise (see the header).
  double measured_mean_mW = 0.0;
  for (const std::size_t k : order_) measured_mean_mW += mean_mW_[k];
  double residual_mW = ctx.link->noise_mW();
  if (strongest_k < n) {
    const double mu_b = mean_mW_[strongest_k];
    const double others_and_noise_mW = mu_b / db_to_linear(strongest.sinr_dB);
    residual_mW = std::max(residual_mW, mu_b + others_and_noise_mW - measured_mean_mW);
  }

  // Fading per measured link.
  if (speed_mps != rho_speed_mps_) {
    rho_ = clarke_correlation(speed_mps, ctx.carrier_GHz, config.l1_period_s);
    rho_speed_mps_ = speed_mps;
  }
  const double rho = rho_;
  for (Link& l : links_) l.measured = false;
  out.clear();
  double total_mW = residual_mW;
  for (const std::size_t k : order_) {
    const std::int32_t cell = candidates_[k];
    double rsrp_mW = mean_mW_[k];
    if (config.fading) {
      Link* link = find_link(cell);
      const bool fresh = link == nullptr;
      if (fresh) {
        link = &links_.emplace_back();
        link->cell = cell;
      }
      const double q = los_probability_[k];
      bool los = link->los;
      if (q >= 1.0) {
        los = true;
      } else if (fresh || path_m - link->state_drawn_m >= config.los_state_distance_m) {
        los = rng_.uniform01() < q;
        link->state_drawn_m = path_m;
      }
      const double m = los ? ctx.nakagami_m_los : ctx.nakagami_m_nlos;
      const double gain = fresh || los != link->los
                              ? (link->fading.reset(m, rng_), link->fading.gain())
                              : link->fading.step(rho, rng_);
      link->los = los;
      link->measured = true;
      rsrp_mW = (los ? los_mW_[k] : nlos_mW_[k]) * gain;
    }
    out.push_back({cell, rsrp_mW, 0.0});
    total_mW += rsrp_mW;
  }
  // A cell that left the measured set starts afresh when it returns.
  std::erase_if(links_, [](const Link& l) { return !l.measured; });
  for (CellMeasurement& m : out) m.sinr = m.rsrp_mW / (total_mW - m.rsrp_mW);
}

}  // namespace skylink
