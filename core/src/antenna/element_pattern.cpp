#include "skylink/antenna/element_pattern.hpp"

#include <algorithm>

namespace skylink {

ElementPattern::ElementPattern(const AntennaConfig& antenna)
    : theta_3dB_deg_(antenna.vertical_beamwidth_deg),
      phi_3dB_deg_(antenna.horizontal_beamwidth_deg),
      sla_v_dB_(antenna.vertical_sidelobe_dB),
      a_m_dB_(antenna.front_back_ratio_dB),
      max_gain_dBi_(antenna.element_gain_dBi) {}

double ElementPattern::vertical_dB(double theta_deg) const {
  const double off = theta_deg - 90.0;
  return -std::min(vertical_coefficient() * off * off, sla_v_dB_);
}

double ElementPattern::horizontal_dB(double phi_deg) const {
  return -std::min(horizontal_coefficient() * phi_deg * phi_deg, a_m_dB_);
}

double ElementPattern::gain_dBi(double theta_deg, double phi_deg) const {
  const double attenuation_dB = -(vertical_dB(theta_deg) + horizontal_dB(phi_deg));
  return max_gain_dBi_ - std::min(attenuation_dB, a_m_dB_);
}

}  // namespace skylink
