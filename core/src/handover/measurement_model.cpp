#include "skylink/handover/measurement_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "skylink/common/units.hpp"

namespace skylink {
namespace {

constexpr double kDbToNeper = std::numbers::ln10 / 10.0;  // 10^(x/10) = exp(x * kDbToNeper)

}  // namespace

MeasurementModel::MeasurementModel(std::shared_ptr<const MeasurementContext> context,
                                   std::uint64_t seed)
    : context_(std::move(context)), rng_(seed) {}

void MeasurementModel::evaluate_candidates(const Position3& p, const LinkState& strongest,
                                           std::int32_t serving) {
  const MeasurementContext& ctx = *context_;
  // The tile's cells, with their powers when the tile table interpolates them.
  std::size_t known = 0;
  if (ctx.tile_powers) {
    const std::size_t most = ctx.tile_powers->table().max_cells_per_tile + 2;
    los_mW_.resize(most);
    nlos_mW_.resize(most);
    los_probability_.resize(most);
    const auto tile = ctx.tile_powers->powers_at(p, los_mW_.data(), nlos_mW_.data(),
                                                 los_probability_.data(), exact_entries_);
    candidates_.assign(tile.begin(), tile.end());
    known = tile.size();
    if (!exact_entries_.empty()) {
      // The entries the tile cannot interpolate, in one exact evaluation.
      const std::size_t m = exact_entries_.size();
      exact_cells_.resize(m);
      exact_powers_.resize(3 * m);
      for (std::size_t e = 0; e < m; ++e) {
        exact_cells_[e] = tile[static_cast<std::size_t>(exact_entries_[e])];
      }
      ctx.link->state_powers_mW(p, exact_cells_.data(), m, exact_powers_.data(),
                                exact_powers_.data() + m, exact_powers_.data() + 2 * m);
      for (std::size_t e = 0; e < m; ++e) {
        const auto k = static_cast<std::size_t>(exact_entries_[e]);
        los_mW_[k] = exact_powers_[e];
        nlos_mW_[k] = exact_powers_[m + e];
        los_probability_[k] = exact_powers_[2 * m + e];
      }
    }
  } else if (ctx.neighbours) {
    const auto tile = ctx.neighbours->cells_at(p.x_m, p.y_m);
    candidates_.assign(tile.begin(), tile.end());
  } else {
    candidates_.resize(ctx.link->cell_count());
    std::iota(candidates_.begin(), candidates_.end(), 0);
  }
  for (const std::int32_t extra : {strongest.serving, serving}) {
    if (extra >= 0 &&
        std::find(candidates_.begin(), candidates_.end(), extra) == candidates_.end()) {
      candidates_.push_back(extra);
    }
  }
  // The rest exactly.
  const std::size_t n = candidates_.size();
  los_mW_.resize(n);
  nlos_mW_.resize(n);
  los_probability_.resize(n);
  mean_mW_.resize(n);
  ctx.link->state_powers_mW(p, candidates_.data() + known, n - known, los_mW_.data() + known,
                            nlos_mW_.data() + known, los_probability_.data() + known);
  for (std::size_t k = 0; k < n; ++k) {
    // As mean_powers_mW(): the ideal model's association quantity.
    mean_mW_[k] = mean_over_los_state(los_probability_[k], los_mW_[k], nlos_mW_[k]);
  }
}

void MeasurementModel::select_measured(const LinkState& strongest, std::int32_t serving) {
  const MeasurementContext& ctx = *context_;
  const std::size_t n = candidates_.size();
  std::size_t strongest_k = n;
  for (std::size_t k = 0; k < n; ++k) {
    if (candidates_[k] == strongest.serving) strongest_k = k;
  }

  // The serving cell first, then the strongest others by mean power (ties: lower index):
  // the n - measured lowest ranked are left out, found one by one (usually two or three).
  const std::size_t measured =
      std::min(n, static_cast<std::size_t>(ctx.config.measured_cells) + (serving >= 0 ? 1 : 0));
  left_out_.assign(n, 0);
  for (std::size_t dropped = measured; dropped < n; ++dropped) {
    std::size_t lowest = n;
    for (std::size_t k = 0; k < n; ++k) {
      if (left_out_[k] != 0 || candidates_[k] == serving) continue;
      // Ranked lower: a smaller mean power, or an equal one and a higher cell index.
      if (lowest == n || mean_mW_[k] < mean_mW_[lowest] ||
          (mean_mW_[k] == mean_mW_[lowest] && candidates_[k] > candidates_[lowest])) {
        lowest = k;
      }
    }
    left_out_[lowest] = 1;
  }
  order_.clear();
  for (std::size_t k = 0; k < n; ++k) {
    if (left_out_[k] == 0) order_.push_back(k);
  }
  // By cell index (the tile's cells are; an extra appended after them may not be).
  std::sort(order_.begin(), order_.end(),
            [&](std::size_t a, std::size_t b) { return candidates_[a] < candidates_[b]; });

  // Mean power of the cells not measured, plus noise (see the header).
  double measured_mean_mW = 0.0;
  for (const std::size_t k : order_) measured_mean_mW += mean_mW_[k];
  residual_mW_ = ctx.link->noise_mW();
  if (strongest_k < n) {
    const double mu_b = mean_mW_[strongest_k];
    const double others_and_noise_mW = mu_b * std::exp(-kDbToNeper * strongest.sinr_dB);
    residual_mW_ = std::max(residual_mW_, mu_b + others_and_noise_mW - measured_mean_mW);
  }

  // Links follow their cell; a cell new to the set gets a fresh one.
  const bool same_set =
      links_.size() == order_.size() &&
      std::equal(order_.begin(), order_.end(), links_.begin(),
                 [&](std::size_t k, const Link& l) { return candidates_[k] == l.cell; });
  selected_for_ = serving;
  if (same_set) return;
  std::swap(links_, previous_links_);
  links_.clear();
  for (const std::size_t k : order_) {
    const std::int32_t cell = candidates_[k];
    const auto kept = std::find_if(previous_links_.begin(), previous_links_.end(),
                                   [cell](const Link& l) { return l.cell == cell; });
    if (kept != previous_links_.end()) {
      links_.push_back(*kept);
    } else {
      links_.emplace_back().cell = cell;
    }
  }
}

void MeasurementModel::measure(std::size_t sample, const Position3& sample_p, double path_m,
                               double speed_mps, const LinkState& strongest, std::int32_t serving,
                               std::vector<CellMeasurement>& out) {
  const MeasurementContext& ctx = *context_;
  const HandoverConfig& config = ctx.config;
  if (sample != sample_ || serving != selected_for_) {
    const bool serving_known = serving < 0 || std::find(candidates_.begin(), candidates_.end(),
                                                        serving) != candidates_.end();
    if (sample != sample_ || !serving_known) {
      evaluate_candidates(sample_p, strongest, serving);
      sample_ = sample;
    }
    select_measured(strongest, serving);
  }

  // Fading per measured link.
  if (speed_mps != rho_speed_mps_) {
    rho_ = clarke_correlation(speed_mps, ctx.carrier_GHz, config.l1_period_s);
    rho_speed_mps_ = speed_mps;
  }
  const FadingCorrelation rho(rho_);
  out.resize(order_.size());
  double total_mW = residual_mW_;
  for (std::size_t j = 0; j < order_.size(); ++j) {
    const std::size_t k = order_[j];
    double rsrp_mW = mean_mW_[k];
    if (config.fading) {
      Link& link = links_[j];
      const bool fresh = link.fading.components() == 0;
      const double q = los_probability_[k];
      bool los = link.los;
      if (q >= 1.0) {
        los = true;
      } else if (fresh || path_m - link.state_drawn_m >= config.los_state_distance_m) {
        los = rng_.uniform01() < q;
        link.state_drawn_m = path_m;
      }
      const double m = los ? ctx.nakagami_m_los : ctx.nakagami_m_nlos;
      const double gain = fresh || los != link.los
                              ? (link.fading.reset(m, rng_), link.fading.gain())
                              : link.fading.step(rho, rng_);
      link.los = los;
      rsrp_mW = (los ? los_mW_[k] : nlos_mW_[k]) * gain;
    }
    out[j] = {candidates_[k], rsrp_mW, 0.0};
    total_mW += rsrp_mW;
  }
  for (CellMeasurement& m : out) m.sinr = m.rsrp_mW / (total_mW - m.rsrp_mW);
}

}  // namespace skylink
