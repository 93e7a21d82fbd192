#include "skylink/handover/fading_process.hpp"

#include <cmath>
#include <numbers>

#include "skylink/common/units.hpp"

namespace skylink {

double clarke_correlation(double speed_mps, double carrier_GHz, double dt_s) {
  const double doppler_Hz = speed_mps * carrier_GHz * 1e9 / kSpeedOfLight_mps;
  return std::cyl_bessel_j(0.0, 2.0 * std::numbers::pi * doppler_Hz * dt_s);
}

void NakagamiProcess::reset(double m, Rng& rng) {
  n_ = static_cast<int>(std::lround(2.0 * m));
  for (int i = 0; i < n_; ++i) x_[static_cast<std::size_t>(i)] = rng.standard_normal();
}

double NakagamiProcess::step(double rho, Rng& rng) {
  const double innovation = std::sqrt(std::max(0.0, 1.0 - rho * rho));
  for (int i = 0; i < n_; ++i) {
    auto& x = x_[static_cast<std::size_t>(i)];
    x = rho * x + innovation * rng.standard_normal();
  }
  return gain();
}

double NakagamiProcess::gain() const {
  double sum = 0.0;
  for (int i = 0; i < n_; ++i)
    sum += x_[static_cast<std::size_t>(i)] * x_[static_cast<std::size_t>(i)];
  return sum / static_cast<double>(n_);
}

}  // namespace skylink
