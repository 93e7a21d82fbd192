#include "skylink/client/scenario_arg.hpp"
#include "skylink/config/validate_scenario.hpp"
#include "skylink/stress/workers.hpp"

namespace skylink::stress {

Scenario stress_scenario(const StressOptions& options) {
  Scenario scenario = client::load_scenario_arg(options.config);
  MissionConfig& m = scenario.mission;
  const double segment_m = m.path_length_m / static_cast<double>(m.segments);
  m.segments = static_cast<int>(options.max_segments);
  m.path_length_m = segment_m * static_cast<double>(options.max_segments);
  FieldErrors errors = validate_scenario(scenario);
  if (!errors.empty()) throw InputError(std::move(errors));
  return scenario;
}

}  // namespace skylink::stress
