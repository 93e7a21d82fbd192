#include "skylink/channel/uma_av.hpp"

#include <algorithm>
#include <cmath>

#include "skylink/common/units.hpp"

namespace skylink {

UmaAvCoefficients uma_av_coefficients(double uav_height_m, double carrier_GHz) {
  UmaAvCoefficients c;
  const double log_h = std::log10(uav_height_m);
  // TR 36.777 Table B-2, UMa-AV LoS: 28.0 + 22 log10(d3D) + 20 log10(fc).
  c.los_offset_dB = 28.0 + 20.0 * std::log10(carrier_GHz);
  c.los_slope = 22.0;
  // TR 36.777 Table B-2, UMa-AV NLoS: -17.5 + (46 - 7 log10(hUT)) log10(d3D)
  //                                   + 20 log10(40 pi fc / 3).
  c.nlos_offset_dB = -17.5 + 20.0 * std::log10(40.0 * kPi * carrier_GHz / 3.0);
  c.nlos_slope = 46.0 - 7.0 * log_h;
  // TR 36.777 Table B-1, UMa-AV, 22.5 m < hUT <= 100 m; 100 % LoS above.
  c.r1_m = std::max(460.0 * log_h - 700.0, 18.0);
  c.r2_m = 4300.0 * log_h - 3800.0;
  c.always_los = uav_height_m >= 100.0;
  return c;
}

double uma_av_los_path_loss_dB(double d3d_m, double carrier_GHz) {
  return 28.0 + 22.0 * std::log10(d3d_m) + 20.0 * std::log10(carrier_GHz);
}

double uma_av_nlos_path_loss_dB(double d3d_m, double uav_height_m, double carrier_GHz) {
  const UmaAvCoefficients c = uma_av_coefficients(uav_height_m, carrier_GHz);
  return c.nlos_offset_dB + c.nlos_slope * std::log10(d3d_m);
}

double uma_av_los_probability(double d2d_m, double uav_height_m) {
  // Only the height matters for the LoS coefficients; 2 GHz is a placeholder carrier.
  const UmaAvCoefficients c = uma_av_coefficients(uav_height_m, 2.0);
  if (c.always_los || d2d_m <= c.r1_m) return 1.0;
  const double ratio = c.r1_m / d2d_m;
  return ratio + (1.0 - ratio) * std::exp(-d2d_m / c.r2_m);
}

}  // namespace skylink
