#include "skylink/antenna/array_factor.hpp"

#include <cmath>

#include "skylink/common/units.hpp"

namespace skylink {

double array_factor_linear(int elements, double spacing_wavelengths, double cos_theta,
                           double cos_tilt) {
  const double half_psi = kPi * spacing_wavelengths * (cos_theta - cos_tilt);
  return normalised_chebyshev_power(elements, std::cos(half_psi));
}

double array_factor_dB(int elements, double spacing_wavelengths, double theta_deg,
                       double tilt_deg) {
  return linear_to_db(array_factor_linear(elements, spacing_wavelengths,
                                          std::cos(deg_to_rad(theta_deg)),
                                          std::cos(deg_to_rad(tilt_deg))));
}

}  // namespace skylink
