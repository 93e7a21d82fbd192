// Nakagami-m fast fading of one link in time, for the a3 model's measurements
// (docs/model.md Section 10.1).
//
// The power gain is Omega = (1 / 2m) sum_{i < 2m} X_i^2 with X_i standard normal, which is
// Gamma(m, 1/m) with E[Omega] = 1: the paper's Nakagami-m (Section II-B) for 2m an integer.
// Each X_i follows X <- rho X + sqrt(1 - rho^2) W, W standard normal: a first-order
// autoregressive process whose lag-one correlation rho is Clarke's J0(2 pi f_D dt) (Clarke
// 1968), f_D = v f_c / c; the AR(1) approximation of Baddour and Beaulieu (IEEE Trans.
// Wireless Commun. 4(4), 2005). Omega keeps its Gamma marginal at every step.
#pragma once

#include <array>

#include "skylink/mobility/random.hpp"

namespace skylink {

// rho = J0(2 pi f_D dt), f_D = speed / wavelength (Clarke 1968).
double clarke_correlation(double speed_mps, double carrier_GHz, double dt_s);

class NakagamiProcess {
 public:
  static constexpr int kMaxComponents = 20;  // 2m for m up to 10

  // A fresh draw from the stationary law for shape m (2m an integer in [1, 20]).
  void reset(double m, Rng& rng);
  // The next gain, rho the correlation with the previous one's components.
  double step(double rho, Rng& rng);
  double gain() const;
  int components() const { return n_; }

 private:
  std::array<double, kMaxComponents> x_{};
  int n_ = 0;
};

}  // namespace skylink
