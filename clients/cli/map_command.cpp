// skylink map: coverage holes and serving areas over a grid at one height (paper Fig. 2).
#include <spdlog/spdlog.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include "commands.hpp"
#include "map_plots.hpp"
#include "skylink/client/output_files.hpp"
#include "skylink/client/progress_bar.hpp"
#include "skylink/client/scenario_arg.hpp"
#include "skylink/common/csv.hpp"
#include "skylink/config/validate_scenario.hpp"
#include "skylink/network/cells_csv.hpp"
#include "skylink/radiomap/grid.hpp"

namespace skylink::cli {
namespace {

struct MapOptions {
  std::string config;
  double height_m = 0.0;  // 0: the scenario's uav.altitude_m
  double step_m = 10.0;
  std::vector<double> extent;  // xmin,xmax,ymin,ymax; empty: the scenario's area
  std::string out;
  unsigned threads = 0;  // 0: every core
  bool plot = true;
};

GridSpec grid_spec(const MapOptions& o, const Scenario& scenario) {
  FieldErrors errors;
  GridSpec spec;
  spec.height_m = o.height_m > 0.0 ? o.height_m : scenario.uav.altitude_m;
  if (!(spec.height_m > kMinAltitude_m && spec.height_m <= kMaxAltitude_m)) {
    errors.push_back({"--height", format_number(spec.height_m), "(22.5, 300] m"});
  }
  if (!(o.step_m > 0.0 && o.step_m <= 1000.0)) {
    errors.push_back({"--step", format_number(o.step_m), "(0, 1000] m"});
  }
  const double half_w = scenario.network.area_m[0] / 2, half_h = scenario.network.area_m[1] / 2;
  spec.x_min_m = -half_w, spec.x_max_m = half_w, spec.y_min_m = -half_h, spec.y_max_m = half_h;
  if (!o.extent.empty()) {
    if (o.extent.size() != 4) {
      errors.push_back({"--extent", std::to_string(o.extent.size()) + " values",
                        "4 values xmin,xmax,ymin,ymax"});
    } else if (!(o.extent[0] < o.extent[1]) || !(o.extent[2] < o.extent[3])) {
      errors.push_back({"--extent", join_csv({format_number(o.extent[0]), format_number(o.extent[1]),
                                              format_number(o.extent[2]), format_number(o.extent[3])}),
                        "xmin < xmax and ymin < ymax"});
    } else {
      spec.x_min_m = o.extent[0], spec.x_max_m = o.extent[1];
      spec.y_min_m = o.extent[2], spec.y_max_m = o.extent[3];
    }
  }
  spec.step_m = o.step_m;
  if (errors.empty() && static_cast<double>(spec.nx()) * static_cast<double>(spec.ny()) > 5e7) {
    errors.push_back({"--step", format_number(o.step_m), "a step giving at most 5e7 grid points"});
  }
  if (!errors.empty()) throw InputError(std::move(errors));
  return spec;
}

void write_grid_csv(const Grid& grid, const Cells& cells, const std::string& path) {
  std::ofstream out(path);
  out << "x_m,y_m,h_m,serving_cell,rx_dBm,sinr_dB,se_bps_per_Hz,rate_bps,disconnected\n";
  const std::string h = format_number(grid.spec.height_m);
  for (std::size_t j = 0; j < grid.spec.ny(); ++j) {
    const std::string y = format_number(grid.spec.y(j));
    for (std::size_t i = 0; i < grid.spec.nx(); ++i) {
      const GridPoint& p = grid.at(i, j);
      out << format_number(grid.spec.x(i)) << ',' << y << ',' << h << ','
          << cells[static_cast<std::size_t>(p.serving)].cell_id << ',' << format_number(p.rx_dBm)
          << ',' << format_number(p.sinr_dB) << ',' << format_number(p.se_bps_per_Hz) << ','
          << format_number(p.rate_bps) << ',' << (p.disconnected ? 1 : 0) << '\n';
    }
  }
  if (!out) throw std::runtime_error("cannot write " + path);
}

}  // namespace

void add_map_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("map", "Coverage and serving-cell maps at one height");
  auto o = std::make_shared<MapOptions>();
  cmd->add_option("--config", o->config, "Scenario YAML (default: the paper's scenario)");
  cmd->add_option("--height", o->height_m, "UAV height in m, (22.5, 300] (default: uav.altitude_m)");
  cmd->add_option("--step", o->step_m, "Grid step in m")->capture_default_str();
  cmd->add_option("--extent", o->extent, "xmin,xmax,ymin,ymax in m (default: the whole area)")
      ->delimiter(',');
  cmd->add_option("--out", o->out, "Output folder")->required();
  cmd->add_option("--threads", o->threads, "Worker threads (default: every core)");
  cmd->add_flag("!--no-plot", o->plot, "Skip coverage.png and cells.png");
  cmd->callback([o, &exit_code] {
    exit_code = run_command("map", [&] {
      const Scenario scenario = client::load_scenario_arg(o->config);
      const GridSpec spec = grid_spec(*o, scenario);
      const Cells cells = build_network(scenario);
      const LinkModel model(scenario, cells);
      client::ensure_directory(o->out);
      client::write_effective_scenario(o->out, scenario);
      const unsigned threads = o->threads > 0 ? o->threads : std::max(1u, std::thread::hardware_concurrency());
      spdlog::info("map: {} cells, {} x {} points at h={} m, step={} m, {} threads", cells.size(),
                   spec.nx(), spec.ny(), spec.height_m, spec.step_m, threads);

      const auto t0 = std::chrono::steady_clock::now();
      client::ProgressBar bar("map", spec.nx() * spec.ny());
      const Grid grid = evaluate_grid(model, spec, threads,
                                      [&](std::size_t done, std::size_t) { bar.update(done); });
      bar.finish();
      const double compute_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

      write_grid_csv(grid, cells, o->out + "/grid.csv");
      const GridSummary s = summarise_grid(grid);
      nlohmann::json summary{{"height_m", spec.height_m},
                             {"step_m", spec.step_m},
                             {"points", grid.points.size()},
                             {"disconnected_fraction", s.disconnected_fraction},
                             {"serving_cells", s.serving_cells},
                             {"handovers_per_km", s.handovers_per_km},
                             {"handovers", s.handovers},
                             {"flown_km", s.flown_km},
                             {"compute_s", compute_s}};
      client::write_json_file(o->out + "/summary.json", summary);
      spdlog::info("map: disconnected_fraction={:.4f} serving_cells={} handovers_per_km={:.3f} "
                   "({:.2f} s for the grid); wrote {}/{{grid.csv,summary.json}}",
                   s.disconnected_fraction, s.serving_cells, s.handovers_per_km, compute_s, o->out);
      if (o->plot) {
        if (!plot_coverage(grid, cells, o->out) || !plot_serving_cells(grid, cells, o->out)) {
          throw std::runtime_error("plots failed (see above); the CSV and JSON are written");
        }
        spdlog::info("map: wrote {}/{{coverage.png,cells.png}}", o->out);
      }
    });
  });
}

}  // namespace skylink::cli
