// Mean received powers from every cell at one UAV position, averaged over fading
// (E[Omega] = 1), split by LoS state so that the ergodic rate can mix the two.
#pragma once

#include <Eigen/Core>

namespace skylink {

struct Position3 {
  double x_m = 0.0;
  double y_m = 0.0;
  double z_m = 0.0;  // UAV height above ground, h_u
};

// The mean over the LoS state of one link's received power (paper Section II-B):
// p mean_los + (1 - p) mean_nlos, exactly mean_los when the link is LoS for sure.
inline double mean_over_los_state(double p_los, double los_mW, double nlos_mW) {
  return p_los == 1.0 ? los_mW : p_los * los_mW + (1.0 - p_los) * nlos_mW;
}

struct CellPowers {
  Eigen::ArrayXd los_probability;  // Pr^LoS of each link (TR 36.777 Table B-1)
  Eigen::ArrayXd mean_los_mW;      // received power if the link is LoS
  Eigen::ArrayXd mean_nlos_mW;     // received power if the link is NLoS
  Eigen::ArrayXd mean_mW;          // p mean_los + (1 - p) mean_nlos: used for association
  bool all_los = true;             // every link is LoS (h_u >= 100 m, or all within r_1)
};

}  // namespace skylink
