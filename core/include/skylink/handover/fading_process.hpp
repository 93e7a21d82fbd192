// Nakagami-m fast fading of one link in time, for the a3 model's measurements
// (docs/model.md Section 10.1).
//
// The power gain is Omega = (1 / 2m) sum_{i < 2m} X_i^2 with X_i standard normal, which is
// Gamma(m, 1/m) with E[Omega] = 1: the paper's Nakagami-m (Section II-B) for 2m an integer.
// Each X_i follows X <- rho X + sqrt(1 - rho^2) W, W standard normal: a first-order
// autoregressive process whose lag-one correlation rho is Clarke's J0(2 pi f_D dt) (Clarke
// 1968), f_D = v f_c / c; the AR(1) approximation of Baddour and Beaulieu (IEEE Trans.
// Wireless Commun. 4(4), 2005). Omega keeps its Gamma marginal at every step.
//
// The components are not kept: the next sum of squares depends on them only through their
// sum S = 2m Omega. Rotating W so that its first axis lies along X,
//   S' = (rho sqrt(S) + s W_1)^2 + s^2 (W_2^2 + ... + W_2m^2),  s = sqrt(1 - rho^2),
// the second term a chi-square with 2m - 1 degrees of freedom (twice a Gamma((2m - 1) / 2)).
// Drawing S' that way is exact in law, one normal and one Gamma variate per step instead of
// 2m normals.
#pragma once

#include <cmath>

#include "skylink/mobility/fast_rng.hpp"
#include "skylink/mobility/gamma_variate.hpp"

namespace skylink {

// rho = J0(2 pi f_D dt), f_D = speed / wavelength (Clarke 1968).
double clarke_correlation(double speed_mps, double carrier_GHz, double dt_s);

// J0(x) by Abramowitz and Stegun 9.4.1 (|x| <= 3, error < 5e-8) and 9.4.3 (x > 3, error
// < 1e-7): polynomials in (x/3)^2 and 3/x, ~20x cheaper than std::cyl_bessel_j.
double bessel_j0(double x);

// A chi-square variate with k degrees of freedom, k >= 0: 0, Z^2, or 2 Gamma(k / 2).
class ChiSquare {
 public:
  explicit ChiSquare(int degrees = 0);
  double operator()(FastRng& rng) const {
    if (degrees_ == 0) return 0.0;
    if (degrees_ == 1) {
      const double z = rng.ziggurat_normal();
      return z * z;
    }
    return 2.0 *
           gamma_([&rng] { return rng.ziggurat_normal(); }, [&rng] { return rng.uniform01(); });
  }

 private:
  int degrees_;
  GammaVariate gamma_;
};

// One step's correlation, shared by every link of an instant: rho and s = sqrt(1 - rho^2).
struct FadingCorrelation {
  explicit FadingCorrelation(double rho_)
      : rho(rho_), innovation_sq(1.0 - rho_ * rho_), innovation(std::sqrt(innovation_sq)) {}
  double rho;
  double innovation_sq;
  double innovation;
};

class NakagamiProcess {
 public:
  static constexpr int kMaxComponents = 20;  // 2m for m up to 10

  // A fresh draw from the stationary law for shape m (2m an integer in [1, 20]).
  void reset(double m, FastRng& rng);
  // The next gain, rho the correlation with the previous one's components.
  double step(const FadingCorrelation& c, FastRng& rng) {
    if (c.innovation_sq <= 0.0) return gain_;  // at rest: the components do not move
    const double lead = c.rho * std::sqrt(n_ * gain_) + c.innovation * rng.ziggurat_normal();
    gain_ = (lead * lead + c.innovation_sq * rest_(rng)) * inv_n_;
    return gain_;
  }
  double step(double rho, FastRng& rng) { return step(FadingCorrelation(rho), rng); }
  double gain() const { return gain_; }
  int components() const { return n_; }

 private:
  int n_ = 0;
  double inv_n_ = 0.0;
  double gain_ = 0.0;
  ChiSquare all_;   // 2m degrees: the stationary S
  ChiSquare rest_;  // 2m - 1 degrees: the innovation's part across the components
};

}  // namespace skylink
