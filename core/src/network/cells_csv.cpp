#include "skylink/network/cells_csv.hpp"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "skylink/common/csv.hpp"
#include "skylink/config/scenario.hpp"
#include "skylink/network/hex_layout.hpp"

namespace skylink {
namespace {

const std::vector<std::string> kRequiredColumns{"cell_id",  "site_id",     "x_m",     "y_m",
                                                "height_m", "azimuth_deg", "tilt_deg"};
const std::string kOptionalPower = "tx_power_dBm";

struct ColumnRange {
  double min;
  double max;
  const char* allowed;
};

ColumnRange range_of(const std::string& column) {
  if (column == "height_m") return {0.0, 300.0, "[0, 300]"};
  if (column == "azimuth_deg") return {-360.0, 360.0, "[-360, 360]"};
  if (column == "tilt_deg") return {0.0, 180.0, "[0, 180]"};
  if (column == "tx_power_dBm") return {-30.0, 80.0, "[-30, 80]"};
  if (column == "cell_id" || column == "site_id") return {0.0, 2147483647.0, "[0, 2147483647]"};
  return {-1e7, 1e7, "[-1e7, 1e7]"};
}

}  // namespace

CellsLoad read_cells_csv(std::istream& in, const std::string& source_name,
                         double default_tx_power_dBm) {
  CellsLoad load;
  auto error = [&](std::size_t line, const std::string& field, const std::string& value,
                   const std::string& allowed) {
    load.errors.push_back({source_name + ":" + std::to_string(line) + "." + field, value,
                           allowed});
  };

  std::string text;
  if (!std::getline(in, text)) {
    error(1, "header", "", "a header line: cell_id,site_id,x_m,y_m,height_m,azimuth_deg,tilt_deg");
    return load;
  }
  const std::vector<std::string> header = split_csv_line(text);
  std::vector<int> index(kRequiredColumns.size(), -1);
  int power_index = -1;
  for (std::size_t c = 0; c < header.size(); ++c) {
    for (std::size_t earlier = 0; earlier < c; ++earlier) {
      if (header[earlier] == header[c]) error(1, "header", header[c], "each column named once");
    }
    bool known = false;
    for (std::size_t r = 0; r < kRequiredColumns.size(); ++r) {
      if (header[c] == kRequiredColumns[r]) {
        index[r] = static_cast<int>(c);
        known = true;
      }
    }
    if (header[c] == kOptionalPower) {
      power_index = static_cast<int>(c);
      known = true;
    }
    if (!known) error(1, "header", header[c], "columns " + join_csv(kRequiredColumns) + "[," +
                                                   kOptionalPower + "]");
  }
  for (std::size_t r = 0; r < kRequiredColumns.size(); ++r) {
    if (index[r] < 0) error(1, kRequiredColumns[r], "", "a column named " + kRequiredColumns[r]);
  }
  if (!load.errors.empty()) return load;

  Cells cells;
  std::set<int> ids;
  std::size_t line = 1;
  while (std::getline(in, text)) {
    ++line;
    if (text.empty() || text == "\r") continue;
    const std::vector<std::string> fields = split_csv_line(text);
    if (fields.size() != header.size()) {
      error(line, "row", std::to_string(fields.size()) + " columns",
            std::to_string(header.size()) + " columns as in the header");
      continue;
    }
    double values[8];
    bool row_ok = true;
    auto parse = [&](int column, const std::string& name, double& out) {
      const auto parsed = parse_csv_number(fields[static_cast<std::size_t>(column)]);
      const ColumnRange range = range_of(name);
      if (!parsed || !std::isfinite(*parsed) || *parsed < range.min || *parsed > range.max) {
        error(line, name, fields[static_cast<std::size_t>(column)],
              std::string("a finite number in ") + range.allowed);
        row_ok = false;
        return;
      }
      out = *parsed;
    };
    for (std::size_t r = 0; r < kRequiredColumns.size(); ++r) {
      parse(index[r], kRequiredColumns[r], values[r]);
    }
    values[7] = default_tx_power_dBm;
    if (power_index >= 0) parse(power_index, kOptionalPower, values[7]);
    if (!row_ok) continue;
    for (int r : {0, 1}) {
      if (values[r] != std::floor(values[r])) {
        error(line, kRequiredColumns[static_cast<std::size_t>(r)], fields[static_cast<std::size_t>(index[static_cast<std::size_t>(r)])],
              "a non-negative integer");
        row_ok = false;
      }
    }
    if (!row_ok) continue;
    Cell cell;
    cell.cell_id = static_cast<int>(values[0]);
    cell.site_id = static_cast<int>(values[1]);
    cell.x_m = values[2];
    cell.y_m = values[3];
    cell.height_m = values[4];
    cell.azimuth_deg = values[5];
    cell.tilt_deg = values[6];
    cell.tx_power_dBm = values[7];
    if (!ids.insert(cell.cell_id).second) {
      error(line, "cell_id", std::to_string(cell.cell_id), "an id not used by an earlier row");
      continue;
    }
    cells.push_back(cell);
  }
  if (cells.empty() && load.errors.empty()) error(line, "rows", "none", "at least one cell");
  if (load.errors.empty()) load.cells = std::move(cells);
  return load;
}

CellsLoad read_cells_csv_file(const std::string& path, double default_tx_power_dBm) {
  std::ifstream in(path);
  if (!in) {
    CellsLoad load;
    load.errors.push_back({"network.cells_csv", path, "a readable CSV file"});
    return load;
  }
  return read_cells_csv(in, path, default_tx_power_dBm);
}

void write_cells_csv(std::ostream& out, const Cells& cells) {
  out << join_csv(kRequiredColumns) << ',' << kOptionalPower << '\n';
  for (const Cell& c : cells) {
    out << c.cell_id << ',' << c.site_id << ',' << format_number(c.x_m) << ','
        << format_number(c.y_m) << ',' << format_number(c.height_m) << ','
        << format_number(c.azimuth_deg) << ',' << format_number(c.tilt_deg) << ','
        << format_number(c.tx_power_dBm) << '\n';
  }
}

Cells build_network(const Scenario& scenario) {
  if (scenario.network.layout == "csv") {
    CellsLoad load =
        read_cells_csv_file(scenario.network.cells_csv, scenario.network.tx_power_dBm);
    if (!load.cells) throw InputError(std::move(load.errors));
    return std::move(*load.cells);
  }
  return make_hex_layout(scenario.network, scenario.antenna);
}

}  // namespace skylink
