// Cell plans as CSV: cell_id,site_id,x_m,y_m,height_m,azimuth_deg,tilt_deg[,tx_power_dBm]
// The header is required; tx_power_dBm is optional and defaults to network.tx_power_dBm.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>

#include "skylink/common/field_error.hpp"
#include "skylink/network/cell.hpp"

namespace skylink {

struct CellsLoad {
  std::optional<Cells> cells;  // set when there were no errors
  FieldErrors errors;          // every bad row and field, with its line number
};

CellsLoad read_cells_csv(std::istream& in, const std::string& source_name,
                         double default_tx_power_dBm);
CellsLoad read_cells_csv_file(const std::string& path, double default_tx_power_dBm);

// Writes every column, tx_power_dBm included, with full precision, so the file reads back
// to the same cells.
void write_cells_csv(std::ostream& out, const Cells& cells);

// The network of a scenario: generated (layout hex) or read (layout csv). Throws InputError.
Cells build_network(const struct Scenario& scenario);

}  // namespace skylink
