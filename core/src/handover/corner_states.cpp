#include "skylink/handover/corner_states.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <thread>

#include "skylink/handover/neighbour_table.hpp"
#include "table_build.hpp"

namespace skylink {
namespace {

constexpr std::size_t kSubPoints = CornerStates::kSubdivisions + 1;

}  // namespace

CornerStates::CornerStates(const LinkModel& model, const GridSpec& spec, unsigned threads)
    : spec_(spec), nx_(spec.nx()), ny_(spec.ny()), target_rate_bps_(model.target_rate_bps()) {
  const std::size_t keep = std::min(kCornerCells, model.cell_count());
  states_.resize(nx_ * ny_ * kCornerCells);
  for_each_point_ranked(
      model, spec, keep, threads,
      [&](std::size_t i, std::size_t j, LinkWorkspace& ws, const std::vector<std::int32_t>& order) {
        State* out = states_.data() + (j * nx_ + i) * kCornerCells;
        for (std::size_t k = 0; k < keep; ++k) {
          const LinkMetrics m = model.metrics(ws, static_cast<std::size_t>(order[k]));
          out[k] = {order[k], static_cast<float>(m.sinr_dB), static_cast<float>(m.rate_bps)};
        }
      });
  refine_hole_edges(model, threads);
}

bool CornerStates::clear_of_target(const double (&rate_bps)[4], double hole_band_rel) const {
  // As the radio map's corner interpolation: the corners agree on connectivity, each clear
  // of the target by the hole band, so the interpolated rate is on their side of it.
  const bool below = rate_bps[0] < target_rate_bps_;
  for (const double r : rate_bps) {
    if (std::abs(r - target_rate_bps_) < hole_band_rel * target_rate_bps_) return false;
    if ((r < target_rate_bps_) != below) return false;
  }
  return true;
}

void CornerStates::refine_hole_edges(const LinkModel& model, unsigned threads) {
  const std::size_t sx = nx_ - 1, tiles = sx * (ny_ - 1);
  // Per tile, its cells held at all four corners and not clear of the target: each gets a
  // sub-grid of exact states.
  std::vector<std::vector<std::int32_t>> cells(tiles);
  std::vector<std::vector<SubState>> subs(tiles);
  on_threads(threads, [&](std::size_t first_tile, std::size_t step) {
    LinkWorkspace ws = model.make_workspace();
    for (std::size_t tile = first_tile; tile < tiles; tile += step) {
      const std::size_t i = tile % sx, j = tile / sx;
      const auto points = corner_points(i, j);
      for (std::size_t k = 0; k < kCornerCells; ++k) {
        const std::int32_t cell = states_[points[0] * kCornerCells + k].cell;
        if (cell < 0) continue;
        double rate_bps[4];
        bool held = true;
        for (int c = 0; c < 4 && held; ++c) {
          const State* s = find(points[c], cell);
          held = s != nullptr;
          if (held) rate_bps[c] = s->rate_bps;
        }
        if (held && !clear_of_target(rate_bps, kHoleBand_rel)) cells[tile].push_back(cell);
      }
      if (cells[tile].empty()) continue;
      subs[tile].resize(cells[tile].size() * kSubPoints * kSubPoints);
      const double sub_step_m = spec_.step_m / static_cast<double>(kSubdivisions);
      for (std::size_t b = 0; b < kSubPoints; ++b) {
        for (std::size_t a = 0; a < kSubPoints; ++a) {
          model.compute_powers({spec_.x(i) + static_cast<double>(a) * sub_step_m,
                                spec_.y(j) + static_cast<double>(b) * sub_step_m, spec_.height_m},
                               ws);
          for (std::size_t c = 0; c < cells[tile].size(); ++c) {
            const LinkMetrics m = model.metrics(ws, static_cast<std::size_t>(cells[tile][c]));
            subs[tile][c * kSubPoints * kSubPoints + b * kSubPoints + a] = {
                static_cast<float>(m.sinr_dB), static_cast<float>(m.rate_bps)};
          }
        }
      }
    }
  });
  refined_begin_.assign(1, 0);
  refined_begin_.reserve(tiles + 1);
  for (std::size_t tile = 0; tile < tiles; ++tile) {
    for (std::size_t c = 0; c < cells[tile].size(); ++c) {
      refined_.push_back({cells[tile][c], static_cast<std::uint32_t>(sub_states_.size())});
      sub_states_.insert(
          sub_states_.end(),
          subs[tile].begin() + static_cast<std::ptrdiff_t>(c * kSubPoints * kSubPoints),
          subs[tile].begin() + static_cast<std::ptrdiff_t>((c + 1) * kSubPoints * kSubPoints));
    }
    refined_begin_.push_back(static_cast<std::uint32_t>(refined_.size()));
  }
}

std::array<std::size_t, 4> CornerStates::corner_points(std::size_t i, std::size_t j) const {
  return {j * nx_ + i, j * nx_ + i + 1, (j + 1) * nx_ + i, (j + 1) * nx_ + i + 1};
}

const CornerStates::State* CornerStates::find(std::size_t point, std::int32_t cell) const {
  const State* first = states_.data() + point * kCornerCells;
  for (const State* s = first; s != first + kCornerCells; ++s) {
    if (s->cell == cell) return s;
  }
  return nullptr;
}

bool CornerStates::state(const Position3& p, std::int32_t cell, LinkState& out,
                         double sub_band_rel) const {
  if (p.z_m != spec_.height_m) return false;
  const TilePosition at = locate_tile(spec_, nx_, ny_, p.x_m, p.y_m);
  const auto points = corner_points(at.i, at.j);
  double sinr_dB[4], rate_bps[4];
  for (int k = 0; k < 4; ++k) {
    const State* s = find(points[k], cell);
    if (s == nullptr) return false;
    sinr_dB[k] = s->sinr_dB;
    rate_bps[k] = s->rate_bps;
  }
  double fx = at.fx, fy = at.fy;
  if (!clear_of_target(rate_bps, kHoleBand_rel)) {
    // The tile's sub-grid for the cell.
    const Refined* first = refined_.data() + refined_begin_[at.tile];
    const Refined* last = refined_.data() + refined_begin_[at.tile + 1];
    const Refined* r =
        std::find_if(first, last, [cell](const Refined& x) { return x.cell == cell; });
    if (r == last) return false;
    const double n = static_cast<double>(kSubdivisions);
    const auto a = std::min(static_cast<std::size_t>(fx * n), kSubdivisions - 1);
    const auto b = std::min(static_cast<std::size_t>(fy * n), kSubdivisions - 1);
    const SubState* g = sub_states_.data() + r->first;
    const std::size_t sub[4] = {b * kSubPoints + a, b * kSubPoints + a + 1,
                                (b + 1) * kSubPoints + a, (b + 1) * kSubPoints + a + 1};
    for (int k = 0; k < 4; ++k) {
      sinr_dB[k] = g[sub[k]].sinr_dB;
      rate_bps[k] = g[sub[k]].rate_bps;
    }
    if (!clear_of_target(rate_bps, sub_band_rel)) return false;
    fx = fx * n - static_cast<double>(a);
    fy = fy * n - static_cast<double>(b);
  }
  const double rate = lerp2(fx, fy, rate_bps);
  out = {cell, lerp2(fx, fy, sinr_dB), rate, rate < target_rate_bps_};
  return true;
}

}  // namespace skylink
