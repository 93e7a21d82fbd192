// The background of the live map: the scenario's serving-cell and coverage map at one
// altitude (paper Fig. 2), computed once at start with the exact model (`skylink map`'s grid,
// coarser), and the sites and cells to draw on it.
#pragma once

#include <string>

#include "skylink/config/scenario.hpp"
#include "skylink/radiomap/grid.hpp"

namespace skylink::monitor {

// The map as the page's JSON (docs/monitor.md, "/api/map"): grid spec, per point the serving
// cell index and whether it is a coverage hole, and every cell with its site position.
// Throws InputError when the altitude or step is out of range.
std::string coverage_layer_json(const Scenario& scenario, double altitude_m, double step_m,
                                unsigned threads);

}  // namespace skylink::monitor
