#include "skylink/link/ergodic_rate.hpp"

#include <cmath>
#include <numbers>

namespace skylink {
namespace {

// The lower end of the u range sits this far below -ln(mean SNR of the serving link):
// there 1 - M_S(z) ~ z S = e^-18, so the neglected tail is below 2e-8 nats.
constexpr double kLowerTail = 18.0;
// exp(-z) with z = e^u: past u = ln(40) the noise factor is below 5e-18.
const double kUpperLimit = std::log(40.0);
// Stop once the integrand has fallen below this fraction of the running sum.
constexpr double kRelativeCutoff = 1e-13;

}  // namespace

ErgodicRateIntegrator::ErgodicRateIntegrator(double m_los, double m_nlos, double step)
    : m_los_(m_los), m_nlos_(m_nlos), step_(step) {}

ErgodicRateWorkspace ErgodicRateIntegrator::make_workspace(std::size_t cells) const {
  ErgodicRateWorkspace ws;
  ws.a_los.resize(static_cast<Eigen::Index>(cells));
  ws.a_nlos.resize(static_cast<Eigen::Index>(cells));
  ws.p_los.resize(static_cast<Eigen::Index>(cells));
  ws.scratch.resize(static_cast<Eigen::Index>(cells));
  return ws;
}

double ErgodicRateIntegrator::spectral_efficiency(const CellPowers& powers, std::size_t serving,
                                                  double noise_mW, ErgodicRateWorkspace& ws,
                                                  std::size_t* nodes) const {
  const auto j = static_cast<Eigen::Index>(serving);
  const double inv_noise = 1.0 / noise_mW;
  // Gamma MGF (1 + z mean / m)^-m = exp(-m log(1 + z a)) with a = mean / (N m).
  ws.a_los = powers.mean_los_mW * (inv_noise / m_los_);
  const double s_los = ws.a_los[j];
  ws.a_los[j] = 0.0;  // the serving cell is not an interferer: its log term vanishes
  const bool mixture = !powers.all_los;
  double s_nlos = 0.0;
  double p_serving = 1.0;
  if (mixture) {
    ws.a_nlos = powers.mean_nlos_mW * (inv_noise / m_nlos_);
    ws.p_los = powers.los_probability;
    s_nlos = ws.a_nlos[j];
    p_serving = ws.p_los[j];
    ws.a_nlos[j] = 0.0;
    ws.p_los[j] = 1.0;
  }

  // 1 - M_S(z), written with expm1/log1p so that it keeps its precision at small z.
  auto one_minus_mgf_serving = [&](double z) {
    const double los = -std::expm1(-m_los_ * std::log1p(z * s_los));
    if (!mixture || p_serving >= 1.0) return los;
    const double nlos = -std::expm1(-m_nlos_ * std::log1p(z * s_nlos));
    return p_serving * los + (1.0 - p_serving) * nlos;
  };
  // sum_k ln M_Ik(z) over the interferers.
  auto log_mgf_interference = [&](double z) {
    if (!mixture) return -m_los_ * (z * ws.a_los + 1.0).log().sum();
    ws.scratch = ws.p_los * (-m_los_ * (z * ws.a_los + 1.0).log()).exp() +
                 (1.0 - ws.p_los) * (-m_nlos_ * (z * ws.a_nlos + 1.0).log()).exp();
    return ws.scratch.log().sum();
  };

  const double mean_snr = (mixture ? p_serving * s_los * m_los_ + (1.0 - p_serving) * s_nlos * m_nlos_
                                   : s_los * m_los_);
  const double u_low = -std::log(mean_snr) - kLowerTail;
  double sum = 0.0;
  double previous = 0.0;
  std::size_t count = 0;
  for (double u = u_low; u <= kUpperLimit; u = u_low + static_cast<double>(count) * step_) {
    const double z = std::exp(u);
    const double f = one_minus_mgf_serving(z) * std::exp(log_mgf_interference(z) - z);
    ++count;
    sum += f;
    if (f < previous && f < kRelativeCutoff * sum) break;
    previous = f;
  }
  if (nodes != nullptr) *nodes = count;
  return sum * step_ / std::numbers::ln2;
}

}  // namespace skylink
