// skylink cells: writes the scenario's cell layout in the cells CSV format it reads.
#include <spdlog/spdlog.h>

#include <fstream>

#include "commands.hpp"
#include "skylink/client/scenario_arg.hpp"
#include "skylink/network/cells_csv.hpp"

namespace skylink::cli {

void add_cells_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("cells", "Write the network's cells as CSV (readable back)");
  auto config = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("--config", *config, "Scenario YAML (default: the paper's scenario)");
  cmd->add_option("--out", *out, "Output CSV: cell_id,site_id,x_m,y_m,height_m,azimuth_deg,"
                                 "tilt_deg,tx_power_dBm")
      ->required();
  cmd->callback([config, out, &exit_code] {
    exit_code = run_command("cells", [&] {
      const Scenario scenario = client::load_scenario_arg(*config);
      const Cells cells = build_network(scenario);
      std::ofstream file(*out);
      write_cells_csv(file, cells);
      file.close();
      if (!file) throw std::runtime_error("cannot write " + *out);
      spdlog::info("cells: wrote {} cells to {}", cells.size(), *out);
    });
  });
}

}  // namespace skylink::cli
