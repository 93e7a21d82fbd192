// A cell (one sector antenna of a site) and the network: the list of cells the UAV can hear.
#pragma once

#include <vector>

namespace skylink {

struct Cell {
  int cell_id = 0;             // operator's id; what `serving_cell` reports
  int site_id = 0;             // co-located cells share a site
  double x_m = 0.0;            // ENU east, origin at the area centre
  double y_m = 0.0;            // ENU north
  double height_m = 25.0;      // antenna height above ground
  double azimuth_deg = 0.0;    // boresight, counter-clockwise from +x
  double tilt_deg = 102.0;     // electrical steering angle theta_t, zenith convention
  double tx_power_dBm = 46.0;  // P_b, over all PRBs
};

using Cells = std::vector<Cell>;

}  // namespace skylink
