// The exact ergodic spectral efficiency E[log2(1 + SINR)] over Nakagami fading and the
// random LoS state of every link, by Hamdi's lemma (IEEE Trans. Commun. 58(2), 2010):
//
//   E[ln(1 + S / (sum_k I_k + N))]
//     = integral_0^inf (1/z) (1 - M_S(z)) prod_k M_Ik(z) exp(-z N) dz,
//
// M_X(z) = E[exp(-z X)], a two-term mixture of Gamma MGFs per link (channel/nakagami.hpp).
// Powers are normalised by N and z = exp(u), which turns the integral into
//   integral_R (1 - M_S(e^u)) prod_k M_Ik(e^u) exp(-e^u) du,
// an analytic integrand that decays exponentially at both ends. The trapezoid rule with
// step h converges geometrically, with error about exp(-pi^2 / h): h = 0.5 gives ~1e-9.
// No Monte Carlo is involved: the answer is deterministic.
#pragma once

#include <Eigen/Core>
#include <cstddef>

#include "skylink/link/cell_powers.hpp"

namespace skylink {

struct ErgodicRateWorkspace {
  Eigen::ArrayXd a_los, a_nlos, p_los;  // normalised means divided by m, per cell
  Eigen::ArrayXd scratch;
};

class ErgodicRateIntegrator {
 public:
  ErgodicRateIntegrator(double m_los, double m_nlos, double step);

  ErgodicRateWorkspace make_workspace(std::size_t cells) const;

  // E[log2(1 + SINR)] in bit/s/Hz with cell `serving` serving and every other cell
  // interfering, noise power noise_mW. `nodes`, when given, receives the number of
  // integrand evaluations (for benchmarks and tests).
  double spectral_efficiency(const CellPowers& powers, std::size_t serving, double noise_mW,
                             ErgodicRateWorkspace& ws, std::size_t* nodes = nullptr) const;

  double step() const { return step_; }

 private:
  double m_los_;
  double m_nlos_;
  double step_;
};

}  // namespace skylink
