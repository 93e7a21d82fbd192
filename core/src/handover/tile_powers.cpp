#include "skylink/handover/tile_powers.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <thread>

#include "table_build.hpp"

namespace skylink {
namespace {

constexpr double kDbToNeper = std::numbers::ln10 / 10.0;  // 10^(x/10) = exp(x * kDbToNeper)

// Where the interpolation is checked inside a tile (fractions of its side, both axes).
constexpr double kCheckOffsets[] = {0.25, 0.5, 0.75};

}  // namespace

TilePowers::TilePowers(const LinkModel& model, std::shared_ptr<const NeighbourTable> table,
                       unsigned threads)
    : table_(std::move(table)), nx_(table_->spec.nx()), ny_(table_->spec.ny()) {
  const NeighbourTable& t = *table_;
  const std::size_t sx = nx_ - 1, tiles = t.begin.size() - 1;
  const std::size_t entries = t.cells.size();
  los_dB_.resize(entries);
  nlos_dB_.resize(entries);
  los_probability_.resize(entries);
  exact_.assign(entries, 0);
  auto build = [&](std::size_t first_tile, std::size_t step) {
    std::vector<double> los(model.cell_count()), nlos(model.cell_count()), p(model.cell_count());
    for (std::size_t tile = first_tile; tile < tiles; tile += step) {
      const std::size_t i = tile % sx, j = tile / sx;
      const std::int32_t* cells = t.cells.data() + t.begin[tile];
      const std::size_t first = t.begin[tile];
      const std::size_t n = t.begin[tile + 1] - first;
      for (int c = 0; c < 4; ++c) {
        const Position3 corner{t.spec.x(i + static_cast<std::size_t>(c & 1)),
                               t.spec.y(j + static_cast<std::size_t>(c >> 1)), t.spec.height_m};
        model.state_powers_mW(corner, cells, n, los.data(), nlos.data(), p.data());
        for (std::size_t k = 0; k < n; ++k) {
          los_dB_[first + k][c] = static_cast<float>(10.0 * std::log10(los[k]));
          nlos_dB_[first + k][c] = static_cast<float>(10.0 * std::log10(nlos[k]));
          los_probability_[first + k][c] = static_cast<float>(p[k]);
        }
      }
      // The check: the interpolation against the exact powers inside the tile. An antenna
      // null between the corners (the array factor's zeros) fails it; such entries are
      // evaluated exactly at every sample.
      for (const double fy : kCheckOffsets) {
        for (const double fx : kCheckOffsets) {
          const Position3 inside{t.spec.x(i) + fx * t.spec.step_m, t.spec.y(j) + fy * t.spec.step_m,
                                 t.spec.height_m};
          model.state_powers_mW(inside, cells, n, los.data(), nlos.data(), p.data());
          for (std::size_t k = 0; k < n; ++k) {
            const std::size_t e = first + k;
            if (!within_tolerance(fx, fy, los_dB_[e], nlos_dB_[e], los_probability_[e], los[k],
                                  nlos[k], p[k])) {
              exact_[e] = 1;
            }
          }
        }
      }
    }
  };
  on_threads(threads, build);

  const bool all_los =
      std::all_of(los_probability_.begin(), los_probability_.end(),
                  [](const Corners& p) {
                    return std::all_of(p.begin(), p.end(), [](float v) { return v == 1.0f; });
                  }) &&
      nlos_dB_ == los_dB_;
  if (all_los) {
    nlos_dB_ = {};
    los_probability_ = {};
  }
}

std::span<const std::int32_t> TilePowers::powers_at(const Position3& p, double* los_mW,
                                                    double* nlos_mW, double* los_probability,
                                                    std::vector<std::int32_t>& exact) const {
  const NeighbourTable& t = *table_;
  const TilePosition at = locate_tile(t.spec, nx_, ny_, p.x_m, p.y_m);
  const std::uint32_t first = t.begin[at.tile], last = t.begin[at.tile + 1];
  exact.clear();
  for (std::uint32_t e = first; e < last; ++e) {
    const std::size_t k = e - first;
    if (exact_[e] != 0) {
      exact.push_back(static_cast<std::int32_t>(k));
      continue;
    }
    // In single precision, as stored: expf is the cheaper exponential.
    los_mW[k] = std::exp(static_cast<float>(kDbToNeper * lerp2(at.fx, at.fy, los_dB_[e])));
    if (nlos_dB_.empty()) {
      nlos_mW[k] = los_mW[k];
      los_probability[k] = 1.0;
    } else {
      nlos_mW[k] = std::exp(kDbToNeper * lerp2(at.fx, at.fy, nlos_dB_[e]));
      const Corners& q = los_probability_[e];
      const bool sure = q[0] == 1.0f && q[1] == 1.0f && q[2] == 1.0f && q[3] == 1.0f;
      los_probability[k] = sure ? 1.0 : std::min(1.0, lerp2(at.fx, at.fy, q));
    }
  }
  return {t.cells.data() + first, t.cells.data() + last};
}

double TilePowers::exact_fraction() const {
  return exact_.empty() ? 0.0
                        : static_cast<double>(std::count(exact_.begin(), exact_.end(), 1)) /
                              static_cast<double>(exact_.size());
}

bool TilePowers::within_tolerance(double fx, double fy, const Corners& los_dB,
                                  const Corners& nlos_dB, const Corners& probability, double los_mW,
                                  double nlos_mW, double p) {
  const double error_dB = std::max(std::abs(lerp2(fx, fy, los_dB) - 10.0 * std::log10(los_mW)),
                                   std::abs(lerp2(fx, fy, nlos_dB) - 10.0 * std::log10(nlos_mW)));
  return error_dB <= kTolerance_dB &&
         std::abs(lerp2(fx, fy, probability) - p) <= kTolerance_probability;
}

std::size_t TilePowers::memory_bytes() const {
  return (los_dB_.size() + nlos_dB_.size() + los_probability_.size()) * sizeof(Corners) +
         exact_.size();
}

}  // namespace skylink
