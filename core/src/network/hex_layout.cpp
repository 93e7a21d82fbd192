#include "skylink/network/hex_layout.hpp"

#include <cmath>

namespace skylink {

Cells make_hex_layout(const NetworkConfig& network, const AntennaConfig& antenna) {
  // Rows of the hexagonal lattice are isd * sqrt(3)/2 apart; odd rows shift by isd/2.
  const double half_w = network.area_m[0] / 2.0;
  const double half_h = network.area_m[1] / 2.0;
  const double row_pitch_m = network.isd_m * std::sqrt(3.0) / 2.0;
  const double eps_m = 1e-6 * network.isd_m;  // keep lattice points that sit on the edge

  Cells cells;
  int site_id = 0;
  const int max_row = static_cast<int>(std::floor((half_h + eps_m) / row_pitch_m));
  for (int row = -max_row; row <= max_row; ++row) {
    const double y_m = row * row_pitch_m;
    const double shift_m = (row % 2 != 0) ? network.isd_m / 2.0 : 0.0;
    const int max_col = static_cast<int>(std::ceil((half_w + shift_m) / network.isd_m)) + 1;
    for (int col = -max_col; col <= max_col; ++col) {
      const double x_m = col * network.isd_m + shift_m;
      if (std::abs(x_m) > half_w + eps_m) continue;
      for (double azimuth_deg : network.sector_azimuths_deg) {
        Cell cell;
        cell.cell_id = static_cast<int>(cells.size());
        cell.site_id = site_id;
        cell.x_m = x_m;
        cell.y_m = y_m;
        cell.height_m = network.bs_height_m;
        cell.azimuth_deg = azimuth_deg;
        cell.tilt_deg = antenna.electrical_tilt_deg;
        cell.tx_power_dBm = network.tx_power_dBm;
        cells.push_back(cell);
      }
      ++site_id;
    }
  }
  return cells;
}

}  // namespace skylink
