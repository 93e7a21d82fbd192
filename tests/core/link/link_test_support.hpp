// Shared helpers of the link tests: an independent, scalar evaluation of the paper's
// received power (Section II-B) and a Monte Carlo estimate of E[log2(1 + SINR)].
#pragma once

#include <cstddef>
#include <cstdint>

#include "skylink/config/scenario.hpp"
#include "skylink/link/cell_powers.hpp"
#include "skylink/network/cell.hpp"

namespace skylink::test {

// One link computed from the scalar functions: uma_av_*, ElementPattern and array_factor_dB.
struct HandLink {
  double p_los = 1.0;
  double budget_dBm = 0.0;  // everything but the path loss: 10 log10(n_u/n_t) + P_b + G_E + G_A
  double los_dBm = 0.0;     // 10 log10(n_u/n_t) + P_b + G_E + G_A - PL_LoS
  double nlos_dBm = 0.0;    // the same with PL_NLoS
  double mean_mW = 0.0;     // p 10^(los/10) + (1 - p) 10^(nlos/10)
  double theta_deg = 0.0;
  double phi_deg = 0.0;  // from boresight, in (-180, 180]
};

HandLink hand_link(const Scenario& scenario, const Cell& cell, const Position3& p);

// A single cell at the origin: mast 25 m, boresight 30 deg, tilt 102 deg, 46 dBm.
Cell single_cell();

struct MonteCarloEstimate {
  double mean = 0.0;
  double standard_error = 0.0;
};

// Draws the LoS state of every link with its probability and Gamma(m, 1/m) fading, and
// averages log2(1 + S / (N + sum I)) over `draws` draws with cell `serving` serving.
MonteCarloEstimate monte_carlo_spectral_efficiency(const CellPowers& powers, std::size_t serving,
                                                   double noise_mW, double m_los, double m_nlos,
                                                   std::size_t draws, std::uint64_t seed);

}  // namespace skylink::test
