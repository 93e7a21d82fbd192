// The radio link of a UAV to the network (paper Section II): per-cell received powers,
// association to the strongest mean power, mean SINR and the exact ergodic rate.
//
// Received power from cell k, in dB (paper Section II-B):
//   P_k = 10 log10(n_u / n_t) + P_b + G_b(theta_k, phi_k) - PL_k + 10 log10(Omega_k)
// with G_b = G_E + G_A (element_pattern.hpp, array_factor.hpp) and PL from uma_av.hpp.
#pragma once

#include <cstddef>
#include <vector>

#include "skylink/config/scenario.hpp"
#include "skylink/link/cell_powers.hpp"
#include "skylink/link/ergodic_rate.hpp"
#include "skylink/network/cell.hpp"

namespace skylink {

struct LinkMetrics {
  std::size_t serving = 0;     // index into cells()
  int serving_cell_id = 0;     // the operator's cell_id
  double rx_dBm = 0.0;         // mean received power from the serving cell
  double sinr_dB = 0.0;        // mean SINR: S / (N + sum_k I_k), each a mean power
  double se_bps_per_Hz = 0.0;  // E[log2(1 + SINR)] over fading and LoS state
  double rate_bps = 0.0;       // W E[log2(1 + SINR)], W = n_u * PRB bandwidth
  bool disconnected = false;   // rate_bps < target rate (paper Section II-C)
};

// Everything one evaluation needs, allocated once per thread and reused: evaluation then
// allocates nothing.
struct LinkWorkspace {
  CellPowers powers;
  ErgodicRateWorkspace rate;
  // Per-site and per-cell intermediates of compute_powers().
  Eigen::ArrayXd site_dx, site_dy, site_dz, site_d2d_sq, site_d3d, site_cos_theta, site_theta_deg,
      site_phi_deg, site_log10_d3d, site_vertical_dB, site_p_los;
  Eigen::ArrayXd cell_a, cell_b, cell_c, cell_gain_dB, cell_array_factor;
};

class LinkModel {
 public:
  LinkModel(const Scenario& scenario, Cells cells);

  const Cells& cells() const { return cells_; }
  std::size_t cell_count() const { return cells_.size(); }
  double noise_mW() const { return noise_mW_; }
  double bandwidth_Hz() const { return bandwidth_Hz_; }
  double target_rate_bps() const { return target_rate_bps_; }

  // A workspace sized for this network; one per thread.
  LinkWorkspace make_workspace() const;

  // Mean received powers of every cell at p, into ws.powers.
  // Precondition: 22.5 < p.z_m <= 300 (validated at the input edge).
  void compute_powers(const Position3& p, LinkWorkspace& ws) const;

  // Mean received power of a few cells at p, out[k] for cells[k]: compute_powers()'s
  // mean_mW for just those cells (the radio map's border squares decide association with it).
  void mean_powers_mW(const Position3& p, const std::int32_t* cells, std::size_t n,
                      double* out) const;

  // The same cells' powers by LoS state and their LoS probability (TR 36.777 Table B-1):
  // the a3 model draws each link's state (docs/model.md Section 10).
  void state_powers_mW(const Position3& p, const std::int32_t* cells, std::size_t n, double* los_mW,
                       double* nlos_mW, double* los_probability) const;

  // The strongest cell by mean received power (ties: lowest index).
  std::size_t strongest(const CellPowers& powers) const;

  // Mean SINR of a given serving cell, without the rate: the cheap part of metrics().
  LinkMetrics mean_metrics(const CellPowers& powers, std::size_t serving) const;

  // Everything, including the exact ergodic rate, for a given serving cell, from the
  // powers last computed into ws.
  LinkMetrics metrics(LinkWorkspace& ws, std::size_t serving) const;

  // Convenience: powers, strongest association and metrics in one call.
  LinkMetrics evaluate(const Position3& p, LinkWorkspace& ws) const;

  const ErgodicRateIntegrator& rate_integrator() const { return rate_; }

 private:
  template <class Sink>
  void for_each_cell_power(const Position3& p, const std::int32_t* cells, std::size_t n,
                           Sink&& sink) const;

  Cells cells_;
  // Co-located cells share a site: geometry and path loss are computed once per site.
  Eigen::ArrayXd site_x_m_, site_y_m_, site_height_m_;
  Eigen::ArrayXi cell_site_;  // site index of each cell
  Eigen::ArrayXd cell_azimuth_deg_, cell_cos_tilt_, cell_const_dB_;
  ErgodicRateIntegrator rate_;
  double carrier_GHz_;
  int elements_;
  double spacing_wavelengths_;
  double vertical_coeff_, horizontal_coeff_, sidelobe_dB_, front_back_dB_;
  double noise_mW_;
  double bandwidth_Hz_;
  double target_rate_bps_;
};

}  // namespace skylink
