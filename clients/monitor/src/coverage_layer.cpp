#include "skylink/monitor/coverage_layer.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "skylink/common/field_error.hpp"
#include "skylink/config/validate_scenario.hpp"
#include "skylink/link/link_model.hpp"
#include "skylink/network/cells_csv.hpp"

namespace skylink::monitor {

std::string coverage_layer_json(const Scenario& scenario, double altitude_m, double step_m,
                                unsigned threads) {
  FieldErrors errors;
  if (!(altitude_m > kMinAltitude_m && altitude_m <= kMaxAltitude_m)) {
    errors.push_back({"--altitude-m", fmt::format("{}", altitude_m), "(22.5, 300] m"});
  }
  if (!(step_m >= 5.0 && step_m <= 500.0)) {
    errors.push_back({"--map-step-m", fmt::format("{}", step_m), "[5, 500] m"});
  }
  if (!errors.empty()) throw InputError(std::move(errors));

  const Cells cells = build_network(scenario);
  const LinkModel model(scenario, cells);
  GridSpec spec;
  spec.x_min_m = -scenario.network.area_m[0] / 2;
  spec.x_max_m = scenario.network.area_m[0] / 2;
  spec.y_min_m = -scenario.network.area_m[1] / 2;
  spec.y_max_m = scenario.network.area_m[1] / 2;
  spec.step_m = step_m;
  spec.height_m = altitude_m;
  const Grid grid = evaluate_grid(model, spec, threads);

  nlohmann::json serving = nlohmann::json::array(), hole = nlohmann::json::array();
  for (const GridPoint& p : grid.points) {
    serving.push_back(p.serving);
    hole.push_back(p.disconnected ? 1 : 0);
  }
  nlohmann::json cell_list = nlohmann::json::array();
  for (const Cell& c : cells) {
    cell_list.push_back({{"cell_id", c.cell_id},
                         {"site_id", c.site_id},
                         {"x_m", c.x_m},
                         {"y_m", c.y_m},
                         {"azimuth_deg", c.azimuth_deg}});
  }
  const nlohmann::json out{
      {"altitude_m", altitude_m},
      {"target_rate_bps", scenario.link.target_rate_bps},
      {"grid",
       {{"x_min_m", spec.x_min_m},
        {"y_min_m", spec.y_min_m},
        {"step_m", spec.step_m},
        {"nx", spec.nx()},
        {"ny", spec.ny()},
        {"serving", serving},  // row-major from the south-west corner: index j * nx + i
        {"hole", hole}}},
      {"cells", cell_list}};
  return out.dump();
}

}  // namespace skylink::monitor
