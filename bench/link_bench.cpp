// Per-position cost of the link model on the paper's scenario (135 cells), against a
// straightforward scalar implementation measured in the same run.
#include <benchmark/benchmark.h>

#include <cmath>

#include "skylink/antenna/array_factor.hpp"
#include "skylink/antenna/element_pattern.hpp"
#include "skylink/channel/uma_av.hpp"
#include "skylink/common/units.hpp"
#include "skylink/link/link_model.hpp"
#include "skylink/mobility/random.hpp"
#include "skylink/network/hex_layout.hpp"

namespace {

using namespace skylink;

constexpr std::size_t kPositions = 4096;

struct Fixture {
  Scenario scenario;
  Cells cells = make_hex_layout(scenario.network, scenario.antenna);
  LinkModel model{scenario, cells};
  std::vector<Position3> positions;

  explicit Fixture(double height_m) {
    scenario.uav.altitude_m = height_m;
    Rng rng(42);
    for (std::size_t i = 0; i < kPositions; ++i) {
      positions.push_back({rng.uniform(-3000, 3000), rng.uniform(-3000, 3000), height_m});
    }
  }
};

// The baseline: mean powers, association and mean SINR cell by cell with the scalar
// functions (libm trigonometry, one path loss per cell, no batching).
double scalar_mean_sinr_dB(const Fixture& f, const Position3& p) {
  const ElementPattern element(f.scenario.antenna);
  const double share_dB = linear_to_db(1.0 / f.scenario.network.prb_total);
  double best = 0.0, total = 0.0;
  for (const Cell& c : f.cells) {
    const double dx = p.x_m - c.x_m, dy = p.y_m - c.y_m, dz = p.z_m - c.height_m;
    const double d2 = std::hypot(dx, dy), d3 = std::hypot(d2, dz);
    const double theta_deg = rad_to_deg(std::atan2(d2, dz));
    const double phi_deg = wrap_deg(rad_to_deg(std::atan2(dy, dx)) - c.azimuth_deg);
    const double gain_dB = element.gain_dBi(theta_deg, phi_deg) +
                           array_factor_dB(f.scenario.antenna.elements,
                                           f.scenario.antenna.spacing_wavelengths, theta_deg,
                                           c.tilt_deg);
    const double p_los = uma_av_los_probability(d2, p.z_m);
    const double base_dB = share_dB + c.tx_power_dBm + gain_dB;
    const double mean_mW =
        p_los * dBm_to_mW(base_dB - uma_av_los_path_loss_dB(d3, f.scenario.network.carrier_GHz)) +
        (1.0 - p_los) *
            dBm_to_mW(base_dB - uma_av_nlos_path_loss_dB(d3, p.z_m, f.scenario.network.carrier_GHz));
    best = std::max(best, mean_mW);
    total += mean_mW;
  }
  return linear_to_db(best / (f.model.noise_mW() + total - best));
}

void BM_ScalarBaselineMeanSinr(benchmark::State& state) {
  const Fixture f(static_cast<double>(state.range(0)));
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(scalar_mean_sinr_dB(f, f.positions[i++ % kPositions]));
  }
}

void BM_MeanPowersAssociationSinr(benchmark::State& state) {
  const Fixture f(static_cast<double>(state.range(0)));
  LinkWorkspace ws = f.model.make_workspace();
  std::size_t i = 0;
  for (auto _ : state) {
    f.model.compute_powers(f.positions[i++ % kPositions], ws);
    benchmark::DoNotOptimize(f.model.mean_metrics(ws.powers, f.model.strongest(ws.powers)));
  }
}

void BM_WithErgodicRate(benchmark::State& state) {
  const Fixture f(static_cast<double>(state.range(0)));
  LinkWorkspace ws = f.model.make_workspace();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.model.evaluate(f.positions[i++ % kPositions], ws));
  }
}

}  // namespace

BENCHMARK(BM_ScalarBaselineMeanSinr)->Arg(50)->Arg(150);
BENCHMARK(BM_MeanPowersAssociationSinr)->Arg(50)->Arg(150);
BENCHMARK(BM_WithErgodicRate)->Arg(50)->Arg(150);
BENCHMARK_MAIN();
