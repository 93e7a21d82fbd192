// skylink power: the rotary-wing propulsion power curve (Zeng, Xu, Zhang 2019, Eq. (12)).
#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "skylink/client/scenario_arg.hpp"
#include "skylink/common/csv.hpp"
#include "skylink/power/rotary_wing_power.hpp"

namespace skylink::cli {

void add_power_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "power", "UAV propulsion power and energy per metre from 0 to v_max in 0.1 m/s steps");
  auto config = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("--config", *config, "Scenario YAML (default: the paper's scenario)");
  cmd->add_option("--out", *out, "Output CSV (default stdout): v_mps,power_W,energy_per_m_J");
  cmd->callback([=, &exit_code] {
    exit_code = run_command("power", [&] {
      const Scenario scenario = client::load_scenario_arg(*config);
      const RotaryWingPower model(scenario.uav.power);
      std::ofstream file;
      if (!out->empty()) file.open(*out);
      std::ostream& os = out->empty() ? std::cout : file;
      os << "v_mps,power_W,energy_per_m_J\n";
      const auto steps = static_cast<int>(std::floor(scenario.uav.v_max_mps * 10.0 + 1e-9));
      for (int k = 0; k <= steps; ++k) {
        const double v_mps = k / 10.0;
        const double e = model.energy_per_m_J(v_mps);
        os << format_number(v_mps) << ',' << format_number(model.power_W(v_mps)) << ','
           << (std::isinf(e) ? std::string("inf") : format_number(e)) << '\n';
      }
      os.flush();
      if (!os) throw std::runtime_error("cannot write " + (out->empty() ? "stdout" : *out));
      const double v_me = model.min_power_speed_mps(0.0, scenario.uav.v_max_mps);
      const double v_mr = model.max_range_speed_mps(0.0, scenario.uav.v_max_mps);
      const std::string summary = fmt::format(
          "hover_power_W={} V_me_mps={} P(V_me)_W={} V_mr_mps={} energy_per_m(V_mr)_J={}",
          format_number(model.hover_power_W()), format_number(v_me),
          format_number(model.power_W(v_me)), format_number(v_mr),
          format_number(model.energy_per_m_J(v_mr)));
      // The table may be on stdout: the summary then goes to stderr to keep the CSV clean.
      (out->empty() ? std::cerr : std::cout) << summary << '\n';
    });
  });
}

}  // namespace skylink::cli
