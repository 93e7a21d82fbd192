#include "link_test_support.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "skylink/antenna/array_factor.hpp"
#include "skylink/antenna/element_pattern.hpp"
#include "skylink/channel/uma_av.hpp"
#include "skylink/common/units.hpp"

namespace skylink::test {

HandLink hand_link(const Scenario& scenario, const Cell& cell, const Position3& p) {
  const double dx = p.x_m - cell.x_m;
  const double dy = p.y_m - cell.y_m;
  const double dz = p.z_m - cell.height_m;
  const double d2d = std::hypot(dx, dy);
  const double d3d = std::hypot(d2d, dz);
  HandLink link;
  link.theta_deg = rad_to_deg(std::atan2(d2d, dz));  // zenith angle seen from the mast
  link.phi_deg = wrap_deg(rad_to_deg(std::atan2(dy, dx)) - cell.azimuth_deg);
  const AntennaConfig& a = scenario.antenna;
  const ElementPattern element(a);
  const double gain_dB =
      element.gain_dBi(link.theta_deg, link.phi_deg) +
      array_factor_dB(a.elements, a.spacing_wavelengths, link.theta_deg, cell.tilt_deg) +
      (a.array_gain ? 10.0 * std::log10(a.elements) : 0.0);
  const double share_dB =
      10.0 * std::log10(static_cast<double>(scenario.link.prb_uav) / scenario.network.prb_total);
  const double fc = scenario.network.carrier_GHz;
  link.budget_dBm = share_dB + cell.tx_power_dBm + gain_dB;
  link.los_dBm = link.budget_dBm - uma_av_los_path_loss_dB(d3d, fc);
  link.nlos_dBm = link.budget_dBm - uma_av_nlos_path_loss_dB(d3d, p.z_m, fc);
  link.p_los = uma_av_los_probability(d2d, p.z_m);
  link.mean_mW = link.p_los * std::pow(10.0, link.los_dBm / 10.0) +
                 (1.0 - link.p_los) * std::pow(10.0, link.nlos_dBm / 10.0);
  return link;
}

Cell single_cell() {
  Cell c;
  c.cell_id = 17;
  c.site_id = 3;
  c.x_m = 0.0;
  c.y_m = 0.0;
  c.height_m = 25.0;
  c.azimuth_deg = 30.0;
  c.tilt_deg = 102.0;
  c.tx_power_dBm = 46.0;
  return c;
}

MonteCarloEstimate monte_carlo_spectral_efficiency(const CellPowers& powers, std::size_t serving,
                                                   double noise_mW, double m_los, double m_nlos,
                                                   std::size_t draws, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::gamma_distribution<double> fade_los(m_los, 1.0 / m_los);
  std::gamma_distribution<double> fade_nlos(m_nlos, 1.0 / m_nlos);
  const auto cells = static_cast<std::size_t>(powers.mean_mW.size());
  double sum = 0.0;
  double sum_sq = 0.0;
  for (std::size_t n = 0; n < draws; ++n) {
    double signal_mW = 0.0;
    double interference_mW = 0.0;
    for (std::size_t k = 0; k < cells; ++k) {
      const auto i = static_cast<Eigen::Index>(k);
      const bool los = unit(rng) < powers.los_probability[i];
      const double power_mW =
          los ? powers.mean_los_mW[i] * fade_los(rng) : powers.mean_nlos_mW[i] * fade_nlos(rng);
      (k == serving ? signal_mW : interference_mW) += power_mW;
    }
    const double se = std::log2(1.0 + signal_mW / (noise_mW + interference_mW));
    sum += se;
    sum_sq += se * se;
  }
  const double count = static_cast<double>(draws);
  MonteCarloEstimate estimate;
  estimate.mean = sum / count;
  const double variance = (sum_sq - count * estimate.mean * estimate.mean) / (count - 1.0);
  estimate.standard_error = std::sqrt(std::max(variance, 0.0) / count);
  return estimate;
}

}  // namespace skylink::test
