#include "skylink/link/link_model.hpp"

#include <cmath>
#include <map>
#include <numbers>
#include <tuple>

#include "skylink/antenna/array_factor.hpp"
#include "skylink/channel/uma_av.hpp"
#include "skylink/common/units.hpp"
#include "skylink/common/vector_math.hpp"

namespace skylink {
namespace {

constexpr double kDbToNeper = std::numbers::ln10 / 10.0;  // 10^(x/10) = exp(x * kDbToNeper)
// The 36.777 formulas have a log10(d3D) singularity at the antenna; the model is used from
// 1 m on (a UAV is never within 1 m of a mast at 22.5 m < h_u).
constexpr double kMinDistance_m = 1.0;

}  // namespace

LinkModel::LinkModel(const Scenario& scenario, Cells cells)
    : cells_(std::move(cells)),
      rate_(scenario.channel.nakagami_m_los, scenario.channel.nakagami_m_nlos,
            scenario.link.rate_step),
      carrier_GHz_(scenario.network.carrier_GHz),
      elements_(scenario.antenna.elements),
      spacing_wavelengths_(scenario.antenna.spacing_wavelengths),
      bandwidth_Hz_(scenario.link.prb_uav * scenario.link.prb_bandwidth_Hz),
      target_rate_bps_(scenario.link.target_rate_bps) {
  const AntennaConfig& antenna = scenario.antenna;
  vertical_coeff_ = 12.0 / (antenna.vertical_beamwidth_deg * antenna.vertical_beamwidth_deg);
  horizontal_coeff_ = 12.0 / (antenna.horizontal_beamwidth_deg * antenna.horizontal_beamwidth_deg);
  sidelobe_dB_ = antenna.vertical_sidelobe_dB;
  front_back_dB_ = antenna.front_back_ratio_dB;
  // Noise over the UAV's bandwidth, no noise figure (paper Table I: -204 dBW/Hz).
  noise_mW_ = dBm_to_mW(scenario.channel.noise_dBm_per_Hz + linear_to_db(bandwidth_Hz_));

  // Group cells by antenna position: the sectors of a site share their geometry.
  std::map<std::tuple<double, double, double>, int> site_of_position;
  const auto n = static_cast<Eigen::Index>(cells_.size());
  cell_site_.resize(n);
  cell_azimuth_deg_.resize(n);
  cell_cos_tilt_.resize(n);
  cell_const_dB_.resize(n);
  std::vector<double> sx, sy, sh;
  // 10 log10(n_u / n_t) + P_b + G_E,max [+ 10 log10 N]  (paper Section II-B)
  const double share_dB =
      linear_to_db(static_cast<double>(scenario.link.prb_uav) / scenario.network.prb_total);
  const double array_gain_dB = antenna.array_gain ? linear_to_db(antenna.elements) : 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Cell& c = cells_[static_cast<std::size_t>(i)];
    const auto key = std::make_tuple(c.x_m, c.y_m, c.height_m);
    auto [it, inserted] = site_of_position.try_emplace(key, static_cast<int>(sx.size()));
    if (inserted) {
      sx.push_back(c.x_m);
      sy.push_back(c.y_m);
      sh.push_back(c.height_m);
    }
    cell_site_[i] = it->second;
    cell_azimuth_deg_[i] = c.azimuth_deg;
    cell_cos_tilt_[i] = std::cos(deg_to_rad(c.tilt_deg));
    cell_const_dB_[i] = share_dB + c.tx_power_dBm + antenna.element_gain_dBi + array_gain_dB;
  }
  site_x_m_ = Eigen::Map<Eigen::ArrayXd>(sx.data(), static_cast<Eigen::Index>(sx.size()));
  site_y_m_ = Eigen::Map<Eigen::ArrayXd>(sy.data(), static_cast<Eigen::Index>(sy.size()));
  site_height_m_ = Eigen::Map<Eigen::ArrayXd>(sh.data(), static_cast<Eigen::Index>(sh.size()));
}

LinkWorkspace LinkModel::make_workspace() const {
  LinkWorkspace ws;
  const auto cells = static_cast<Eigen::Index>(cells_.size());
  const Eigen::Index sites = site_x_m_.size();
  ws.powers.los_probability.setOnes(cells);
  ws.powers.mean_los_mW.setZero(cells);
  ws.powers.mean_nlos_mW.setZero(cells);
  ws.powers.mean_mW.setZero(cells);
  ws.rate = rate_.make_workspace(cells_.size());
  for (Eigen::ArrayXd* a : {&ws.site_dx, &ws.site_dy, &ws.site_dz, &ws.site_d2d_sq, &ws.site_d3d,
                            &ws.site_cos_theta, &ws.site_theta_deg, &ws.site_phi_deg,
                            &ws.site_log10_d3d, &ws.site_vertical_dB, &ws.site_p_los}) {
    a->setZero(sites);
  }
  for (Eigen::ArrayXd* a :
       {&ws.cell_a, &ws.cell_b, &ws.cell_c, &ws.cell_gain_dB, &ws.cell_array_factor}) {
    a->setZero(cells);
  }
  return ws;
}

void LinkModel::compute_powers(const Position3& p, LinkWorkspace& ws) const {
  const UmaAvCoefficients pl = uma_av_coefficients(p.z_m, carrier_GHz_);
  const auto sites = static_cast<std::size_t>(site_x_m_.size());
  const auto cells = static_cast<std::size_t>(cells_.size());
  CellPowers& out = ws.powers;

  // Per site: distances, zenith angle theta, azimuth phi and log distance.
  ws.site_dx = p.x_m - site_x_m_;
  ws.site_dy = p.y_m - site_y_m_;
  ws.site_dz = p.z_m - site_height_m_;
  ws.site_d2d_sq = ws.site_dx.square() + ws.site_dy.square();
  ws.site_d3d = (ws.site_d2d_sq + ws.site_dz.square()).sqrt().max(kMinDistance_m);
  ws.site_cos_theta = ws.site_dz / ws.site_d3d;
  // theta = atan2(d2D, dz), vectorised (Eigen's acos is a scalar loop); site_p_los holds d2D.
  ws.site_p_los = ws.site_d2d_sq.sqrt();
  vector_atan2(ws.site_p_los.data(), ws.site_dz.data(), ws.site_theta_deg.data(), sites);
  ws.site_theta_deg *= 180.0 / kPi;
  vector_atan2(ws.site_dy.data(), ws.site_dx.data(), ws.site_phi_deg.data(), sites);
  ws.site_phi_deg *= 180.0 / kPi;
  ws.site_log10_d3d = ws.site_d3d.log() * (1.0 / std::numbers::ln10);
  // A_E,V(theta) = -min(12 ((theta - 90)/theta_3dB)^2, SLA_v)   (TR 36.873 Table 7.1-1)
  ws.site_vertical_dB = -(vertical_coeff_ * (ws.site_theta_deg - 90.0).square()).min(sidelobe_dB_);

  // Per cell. cell_a: azimuth from boresight, wrapped to [-180, 180].
  ws.cell_a = ws.site_phi_deg(cell_site_) - cell_azimuth_deg_;
  ws.cell_a -= 360.0 * (ws.cell_a * (1.0 / 360.0)).round();
  // A_E = -min(-(A_E,V + A_E,H), A_m) with A_E,H = -min(12 (phi/phi_3dB)^2, A_m)
  ws.cell_gain_dB =
      cell_const_dB_ - (-(ws.site_vertical_dB(cell_site_) -
                          (horizontal_coeff_ * ws.cell_a.square()).min(front_back_dB_)))
                           .min(front_back_dB_);
  // Array factor (U_{N-1}(cos(psi/2)) / N)^2, psi/2 = pi s (cos theta - cos theta_t).
  ws.cell_b = (kPi * spacing_wavelengths_) * (ws.site_cos_theta(cell_site_) - cell_cos_tilt_);
  vector_cos(ws.cell_b.data(), ws.cell_b.data(), cells);
  // Chebyshev recurrence U_{k+1} = 2 c U_k - U_{k-1}, in cell_a (U_{k-1}) and cell_c (U_k).
  ws.cell_a.setOnes();
  ws.cell_c = elements_ == 1 ? ws.cell_a : 2.0 * ws.cell_b;
  for (int k = 2; k < elements_; ++k) {
    ws.cell_a = 2.0 * ws.cell_b * ws.cell_c - ws.cell_a;  // U_k
    ws.cell_a.swap(ws.cell_c);
  }
  ws.cell_array_factor = (ws.cell_c * (1.0 / elements_)).square();

  // P = exp(ln10/10 (const + A_E - PL)) * G_A, LoS path loss of TR 36.777 Table B-2.
  out.mean_los_mW =
      (kDbToNeper *
       (ws.cell_gain_dB - (pl.los_offset_dB + pl.los_slope * ws.site_log10_d3d(cell_site_))))
          .exp() *
      ws.cell_array_factor;

  out.all_los = pl.always_los;
  if (!pl.always_los) {
    // TR 36.777 Table B-1: 1 within r_1, r1/d + (1 - r1/d) exp(-d/r2) beyond.
    // site_p_los holds d2D here (see above); turn it into Pr^LoS in place.
    ws.site_p_los = (ws.site_p_los > pl.r1_m)
                        .select(pl.r1_m / ws.site_p_los + (1.0 - pl.r1_m / ws.site_p_los) *
                                                              (-ws.site_p_los / pl.r2_m).exp(),
                                1.0);
    out.los_probability = ws.site_p_los(cell_site_);
    out.all_los = (out.los_probability >= 1.0).all();
    out.mean_nlos_mW =
        (kDbToNeper *
         (ws.cell_gain_dB - (pl.nlos_offset_dB + pl.nlos_slope * ws.site_log10_d3d(cell_site_))))
            .exp() *
        ws.cell_array_factor;
    out.mean_mW =
        out.los_probability * out.mean_los_mW + (1.0 - out.los_probability) * out.mean_nlos_mW;
  } else {
    out.los_probability.setOnes();
    out.mean_nlos_mW = out.mean_los_mW;
    out.mean_mW = out.mean_los_mW;
  }
}

// compute_powers() for one cell at a time, in the same order of operations; cos and atan2
// are the same element-wise functions, so the two agree to the rounding of exp and log.
// sink(k, los_mW, nlos_mW, p_los) per cell; with h_u >= 100 m every link is LoS and
// sink(k, los_mW, los_mW, 1) is called.
template <class Sink>
void LinkModel::for_each_cell_power(const Position3& p, const std::int32_t* cells, std::size_t n,
                                    Sink&& sink) const {
  // The a3 model asks for a few cells at a time at one height: the coefficients (logarithms
  // of the height) of the last height asked on this thread are kept.
  thread_local double last_height_m = -1.0, last_carrier_GHz = -1.0;
  thread_local UmaAvCoefficients last;
  if (p.z_m != last_height_m || carrier_GHz_ != last_carrier_GHz) {
    last = uma_av_coefficients(p.z_m, carrier_GHz_);
    last_height_m = p.z_m;
    last_carrier_GHz = carrier_GHz_;
  }
  const UmaAvCoefficients& pl = last;
  for (std::size_t k = 0; k < n; ++k) {
    const auto cell = static_cast<Eigen::Index>(cells[k]);
    const int site = cell_site_[cell];
    const double dx = p.x_m - site_x_m_[site];
    const double dy = p.y_m - site_y_m_[site];
    const double dz = p.z_m - site_height_m_[site];
    const double d2d_sq = dx * dx + dy * dy;
    const double d3d = std::max(std::sqrt(d2d_sq + dz * dz), kMinDistance_m);
    const double cos_theta = dz / d3d;
    const double d2d = std::sqrt(d2d_sq);
    double theta = 0.0, phi = 0.0;
    vector_atan2(&d2d, &dz, &theta, 1);
    vector_atan2(&dy, &dx, &phi, 1);
    const double theta_deg = theta * (180.0 / kPi);
    const double phi_deg = phi * (180.0 / kPi);
    const double log10_d3d = std::log(d3d) * (1.0 / std::numbers::ln10);
    // TR 36.873 Table 7.1-1, as in compute_powers().
    const double vertical_dB =
        -std::min(vertical_coeff_ * (theta_deg - 90.0) * (theta_deg - 90.0), sidelobe_dB_);
    double a = phi_deg - cell_azimuth_deg_[cell];
    a -= 360.0 * std::round(a * (1.0 / 360.0));
    const double gain_dB =
        cell_const_dB_[cell] -
        std::min(-(vertical_dB - std::min(horizontal_coeff_ * a * a, front_back_dB_)),
                 front_back_dB_);
    double b = (kPi * spacing_wavelengths_) * (cos_theta - cell_cos_tilt_[cell]);
    vector_cos(&b, &b, 1);
    double u_prev = 1.0, u = elements_ == 1 ? 1.0 : 2.0 * b;
    for (int e = 2; e < elements_; ++e) {
      const double next = 2.0 * b * u - u_prev;  // Chebyshev U_e
      u_prev = u;
      u = next;
    }
    const double array_factor = (u * (1.0 / elements_)) * (u * (1.0 / elements_));
    const double los_mW =
        std::exp(kDbToNeper * (gain_dB - (pl.los_offset_dB + pl.los_slope * log10_d3d))) *
        array_factor;
    if (pl.always_los) {
      sink(k, los_mW, los_mW, 1.0);
      continue;
    }
    // TR 36.777 Table B-1.
    const double p_los =
        d2d > pl.r1_m ? pl.r1_m / d2d + (1.0 - pl.r1_m / d2d) * std::exp(-d2d / pl.r2_m) : 1.0;
    const double nlos_mW =
        std::exp(kDbToNeper * (gain_dB - (pl.nlos_offset_dB + pl.nlos_slope * log10_d3d))) *
        array_factor;
    sink(k, los_mW, nlos_mW, p_los);
  }
}

void LinkModel::mean_powers_mW(const Position3& p, const std::int32_t* cells, std::size_t n,
                               double* out) const {
  for_each_cell_power(p, cells, n,
                      [out](std::size_t k, double los_mW, double nlos_mW, double p_los) {
                        out[k] = mean_over_los_state(p_los, los_mW, nlos_mW);
                      });
}

void LinkModel::state_powers_mW(const Position3& p, const std::int32_t* cells, std::size_t n,
                                double* los_mW, double* nlos_mW, double* los_probability) const {
  for_each_cell_power(p, cells, n, [=](std::size_t k, double los, double nlos, double p_los) {
    los_mW[k] = los;
    nlos_mW[k] = nlos;
    los_probability[k] = p_los;
  });
}

std::size_t LinkModel::strongest(const CellPowers& powers) const {
  Eigen::Index best = 0;
  powers.mean_mW.maxCoeff(&best);
  return static_cast<std::size_t>(best);
}

LinkMetrics LinkModel::mean_metrics(const CellPowers& powers, std::size_t serving) const {
  LinkMetrics m;
  m.serving = serving;
  m.serving_cell_id = cells_[serving].cell_id;
  const double signal_mW = powers.mean_mW[static_cast<Eigen::Index>(serving)];
  const double interference_mW = powers.mean_mW.sum() - signal_mW;
  m.rx_dBm = mW_to_dBm(signal_mW);
  m.sinr_dB = linear_to_db(signal_mW / (noise_mW_ + interference_mW));
  return m;
}

LinkMetrics LinkModel::metrics(LinkWorkspace& ws, std::size_t serving) const {
  LinkMetrics m = mean_metrics(ws.powers, serving);
  m.se_bps_per_Hz = rate_.spectral_efficiency(ws.powers, serving, noise_mW_, ws.rate);
  m.rate_bps = bandwidth_Hz_ * m.se_bps_per_Hz;
  m.disconnected = m.rate_bps < target_rate_bps_;
  return m;
}

LinkMetrics LinkModel::evaluate(const Position3& p, LinkWorkspace& ws) const {
  compute_powers(p, ws);
  return metrics(ws, strongest(ws.powers));
}

}  // namespace skylink
