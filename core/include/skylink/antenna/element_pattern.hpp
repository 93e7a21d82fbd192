// The 3D antenna element of TR 36.873 Table 7.1-1, as the paper writes it (Section II-B):
//   A_E,V(theta) = -min(12 ((theta - 90) / theta_3dB)^2, SLA_v)
//   A_E,H(phi)   = -min(12 (phi / phi_3dB)^2, A_m)
//   A_E          = -min(-(A_E,V + A_E,H), A_m)
//   G_E          = G_E,max + A_E                                            [dBi]
// theta is the zenith angle (90 = horizon), phi the azimuth from boresight, both in degrees.
#pragma once

#include "skylink/config/scenario.hpp"

namespace skylink {

class ElementPattern {
 public:
  explicit ElementPattern(const AntennaConfig& antenna);

  double vertical_dB(double theta_deg) const;
  double horizontal_dB(double phi_deg) const;  // phi in [-180, 180]
  double gain_dBi(double theta_deg, double phi_deg) const;

  double max_gain_dBi() const { return max_gain_dBi_; }
  double vertical_coefficient() const { return 12.0 / (theta_3dB_deg_ * theta_3dB_deg_); }
  double horizontal_coefficient() const { return 12.0 / (phi_3dB_deg_ * phi_3dB_deg_); }
  double sidelobe_dB() const { return sla_v_dB_; }
  double front_back_dB() const { return a_m_dB_; }

 private:
  double theta_3dB_deg_;
  double phi_3dB_deg_;
  double sla_v_dB_;
  double a_m_dB_;
  double max_gain_dBi_;
};

}  // namespace skylink
