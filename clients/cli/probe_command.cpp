// skylink probe: the link metrics at given points (x_m,y_m,h_m), one output row per point.
#include <spdlog/spdlog.h>

#include <cmath>
#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "skylink/client/scenario_arg.hpp"
#include "skylink/common/csv.hpp"
#include "skylink/config/validate_scenario.hpp"
#include "skylink/link/link_model.hpp"
#include "skylink/network/cells_csv.hpp"

namespace skylink::cli {
namespace {

// Reads and checks every row; throws InputError listing every bad row and field.
std::vector<Position3> read_points(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError({{"--points", path, "a readable CSV file with header x_m,y_m,h_m"}});
  FieldErrors errors;
  std::string line;
  if (!std::getline(in, line) || split_csv_line(line) != std::vector<std::string>{"x_m", "y_m", "h_m"}) {
    throw InputError({{path + ":1.header", line, "exactly x_m,y_m,h_m"}});
  }
  std::vector<Position3> points;
  const char* names[] = {"x_m", "y_m", "h_m"};
  for (std::size_t row = 2; std::getline(in, line); ++row) {
    if (line.empty() || line == "\r") continue;
    const auto fields = split_csv_line(line);
    const std::string where = path + ":" + std::to_string(row);
    if (fields.size() != 3) {
      errors.push_back({where + ".row", std::to_string(fields.size()) + " columns", "3 columns"});
      continue;
    }
    double v[3];
    bool ok = true;
    for (int c = 0; c < 3; ++c) {
      const auto parsed = parse_csv_number(fields[static_cast<std::size_t>(c)]);
      if (!parsed || !std::isfinite(*parsed)) {
        errors.push_back({where + "." + names[c], fields[static_cast<std::size_t>(c)], "a finite number"});
        ok = false;
      } else {
        v[c] = *parsed;
      }
    }
    if (!ok) continue;
    if (!(v[2] > kMinAltitude_m && v[2] <= kMaxAltitude_m)) {
      errors.push_back({where + ".h_m", fields[2], "(22.5, 300] (TR 36.777 UMa-AV validity)"});
      continue;
    }
    points.push_back({v[0], v[1], v[2]});
  }
  if (!errors.empty()) throw InputError(std::move(errors));
  return points;
}

}  // namespace

void add_probe_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("probe", "Link metrics at given UAV positions");
  auto config = std::make_shared<std::string>();
  auto points_path = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("--config", *config, "Scenario YAML (default: the paper's scenario)");
  cmd->add_option("--points", *points_path, "Input CSV with header x_m,y_m,h_m")->required();
  cmd->add_option("--out", *out,
                  "Output CSV (default stdout): x_m,y_m,h_m,serving_cell,rx_dBm,sinr_dB,"
                  "se_bps_per_Hz,rate_bps,disconnected");
  cmd->callback([=, &exit_code] {
    exit_code = run_command("probe", [&] {
      const Scenario scenario = client::load_scenario_arg(*config);
      const std::vector<Position3> points = read_points(*points_path);
      const LinkModel model(scenario, build_network(scenario));
      LinkWorkspace ws = model.make_workspace();

      std::ofstream file;
      if (!out->empty()) file.open(*out);
      std::ostream& os = out->empty() ? std::cout : file;
      os << "x_m,y_m,h_m,serving_cell,rx_dBm,sinr_dB,se_bps_per_Hz,rate_bps,disconnected\n";
      std::size_t disconnected = 0;
      for (const Position3& p : points) {
        const LinkMetrics m = model.evaluate(p, ws);
        disconnected += m.disconnected ? 1 : 0;
        os << format_number(p.x_m) << ',' << format_number(p.y_m) << ',' << format_number(p.z_m)
           << ',' << m.serving_cell_id << ',' << format_number(m.rx_dBm) << ','
           << format_number(m.sinr_dB) << ',' << format_number(m.se_bps_per_Hz) << ','
           << format_number(m.rate_bps) << ',' << (m.disconnected ? 1 : 0) << '\n';
      }
      os.flush();
      if (!os) throw std::runtime_error("cannot write " + (out->empty() ? "stdout" : *out));
      spdlog::info("probe: {} points, {} disconnected", points.size(), disconnected);
    });
  });
}

}  // namespace skylink::cli
