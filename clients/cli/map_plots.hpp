// The two map figures of the paper (Fig. 2a coverage holes, Fig. 2b serving areas and
// handover borders), drawn by gnuplot from binary rasters written beside them.
#pragma once

#include <string>
#include <vector>

#include "skylink/mission/segment_result.hpp"
#include "skylink/network/cell.hpp"
#include "skylink/radiomap/grid.hpp"

namespace skylink::cli {

// Writes coverage.png: disconnected points black, connected points light grey.
bool plot_coverage(const Grid& grid, const Cells& cells, const std::string& dir);

// Writes cells.png: each serving area in its own colour, borders between areas in black.
bool plot_serving_cells(const Grid& grid, const Cells& cells, const std::string& dir);

// Writes trajectory.png: the path of samples_csv (t_s,x_m,y_m,...,disconnected) over the
// serving-cell map, green where connected and red where disconnected, outlined in black;
// markers at the first and the last of `samples` (the rows of samples_csv), and a legend.
bool plot_trajectory(const Grid& grid, const Cells& cells, const std::string& dir,
                     const std::string& samples_csv, const std::vector<SampleRecord>& samples,
                     const std::string& title);

}  // namespace skylink::cli
