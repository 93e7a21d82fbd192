// The paper's network: hexagonal sites of three sectors covering the area (Section II-A).
#pragma once

#include "skylink/config/scenario.hpp"
#include "skylink/network/cell.hpp"

namespace skylink {

// Sites on a hexagonal lattice of pitch isd_m with one site at the origin; every lattice
// point inside the area (edges included) gets a site, and each site one cell per sector
// azimuth. Cell ids are 0, 1, 2, ... in site order, then sector order.
Cells make_hex_layout(const NetworkConfig& network, const AntennaConfig& antenna);

}  // namespace skylink
