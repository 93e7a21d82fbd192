// 3GPP TR 36.777 UMa-AV channel for aerial UEs: path loss (Table B-2) and LoS probability
// (Table B-1), valid for 22.5 m < h_UT <= 300 m. The paper (Section II-B) uses both as written.
#pragma once

namespace skylink {

// The distance-independent parts of the UMa-AV formulas at one UAV height and carrier.
// PL_LoS  = los_offset_dB  + los_slope  * log10(d3D)
// PL_NLoS = nlos_offset_dB + nlos_slope * log10(d3D)
// P_LoS   = 1                                   if always_los or d2D <= r1_m
//         = r1/d2D + (1 - r1/d2D) exp(-d2D/r2)  otherwise
struct UmaAvCoefficients {
  double los_offset_dB = 0.0;
  double los_slope = 0.0;
  double nlos_offset_dB = 0.0;
  double nlos_slope = 0.0;
  double r1_m = 0.0;
  double r2_m = 0.0;
  bool always_los = false;  // h_UT >= 100 m: 100 % LoS
};

// Precondition: 22.5 < uav_height_m <= 300 and carrier_GHz > 0 (validated upstream).
UmaAvCoefficients uma_av_coefficients(double uav_height_m, double carrier_GHz);

double uma_av_los_path_loss_dB(double d3d_m, double carrier_GHz);
double uma_av_nlos_path_loss_dB(double d3d_m, double uav_height_m, double carrier_GHz);
double uma_av_los_probability(double d2d_m, double uav_height_m);

}  // namespace skylink
