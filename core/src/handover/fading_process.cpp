#include "skylink/handover/fading_process.hpp"

#include <cmath>
#include <numbers>

#include "skylink/common/units.hpp"

namespace skylink {

double clarke_correlation(double speed_mps, double carrier_GHz, double dt_s) {
  const double doppler_Hz = speed_mps * carrier_GHz * 1e9 / kSpeedOfLight_mps;
  return bessel_j0(2.0 * std::numbers::pi * doppler_Hz * dt_s);
}

double bessel_j0(double x) {
  x = std::abs(x);
  if (x <= 3.0) {
    // Abramowitz and Stegun 9.4.1.
    const double t = (x / 3.0) * (x / 3.0);
    return 1.0 + t * (-2.2499997 +
                      t * (1.2656208 +
                           t * (-0.3163866 + t * (0.0444479 + t * (-0.0039444 + t * 0.0002100)))));
  }
  // Abramowitz and Stegun 9.4.3: J0 = f0 cos(theta0) / sqrt(x).
  const double t = 3.0 / x;
  const double f0 =
      0.79788456 +
      t * (-0.00000077 +
           t * (-0.00552740 +
                t * (-0.00009512 + t * (0.00137237 + t * (-0.00072805 + t * 0.00014476)))));
  const double theta0 =
      x - 0.78539816 +
      t * (-0.04166397 +
           t * (-0.00003954 +
                t * (0.00262573 + t * (-0.00054125 + t * (-0.00029333 + t * 0.00013558)))));
  return f0 * std::cos(theta0) / std::sqrt(x);
}

ChiSquare::ChiSquare(int degrees) : degrees_(degrees), gamma_(degrees >= 2 ? 0.5 * degrees : 1.0) {}

void NakagamiProcess::reset(double m, FastRng& rng) {
  const int n = static_cast<int>(std::lround(2.0 * m));
  if (n != n_) {
    n_ = n;
    inv_n_ = 1.0 / n;
    all_ = ChiSquare(n);
    rest_ = ChiSquare(n - 1);
  }
  gain_ = all_(rng) * inv_n_;
}

}  // namespace skylink
