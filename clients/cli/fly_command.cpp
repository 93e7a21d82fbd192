// skylink fly: one mission with one policy, segment by segment (paper Algorithm 1).
#include <spdlog/spdlog.h>

#include <chrono>
#include <thread>

#include "commands.hpp"
#include "map_plots.hpp"
#include "option_checks.hpp"
#include "skylink/client/mission_outputs.hpp"
#include "skylink/client/output_files.hpp"
#include "skylink/client/scenario_arg.hpp"
#include "skylink/mission/mission_world.hpp"
#include "skylink/mission/policy_spec.hpp"

namespace skylink::cli {
namespace {

struct FlyOptions {
  std::string config;
  std::string policy;
  std::uint64_t seed = 0;
  bool seed_given = false;
  std::string out;
  bool plot = true;
  bool exact = false;
};

// The serving-cell background of trajectory.png, at a coarse step: it is only a picture.
Grid background_grid(const MissionWorld& world) {
  const Scenario& s = world.scenario();
  GridSpec spec;
  spec.x_min_m = -s.network.area_m[0] / 2, spec.x_max_m = s.network.area_m[0] / 2;
  spec.y_min_m = -s.network.area_m[1] / 2, spec.y_max_m = s.network.area_m[1] / 2;
  spec.step_m = std::max(10.0, std::max(s.network.area_m[0], s.network.area_m[1]) / 300.0);
  spec.height_m = s.uav.altitude_m;
  return evaluate_grid(world.link_model(), spec, std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace

void add_fly_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("fly", "Fly one mission with one speed policy");
  auto o = std::make_shared<FlyOptions>();
  cmd->add_option("--config", o->config, "Scenario YAML (default: the paper's scenario)");
  cmd->add_option("--policy", o->policy, "ucb | random | fixed:V | swucb | ducb | thompson")
      ->required();
  cmd->add_option("--seed", o->seed, "Mission seed (default: mission.seed of the scenario)")
      ->check(whole_number())
      ->each([o](const std::string&) { o->seed_given = true; });
  cmd->add_option("--out", o->out, "Output folder")->required();
  cmd->add_flag("!--no-plot", o->plot, "Skip trajectory.png");
  cmd->add_flag("--exact", o->exact, "Exact link model for every sample (no radio map cache)");
  cmd->callback([o, &exit_code] {
    exit_code = run_command("fly", [&] {
      Scenario scenario = client::load_scenario_arg(o->config);
      if (o->seed_given) scenario.mission.seed = o->seed;
      const PolicySpec spec = parse_policy_spec(o->policy);
      const MissionWorld world(scenario);
      Mission mission = world.make_mission(scenario.mission.seed);
      auto policy = make_policy(spec, mission.plan().speeds_mps, scenario.learning,
                                scenario.mission.seed);
      const RewardFunction reward(scenario.learning, mission.plan().speeds_mps, world.power());
      auto sampler = o->exact ? world.make_exact_sampler()
                              : world.make_sampler(scenario.uav.altitude_m);
      client::ensure_directory(o->out);
      client::write_effective_scenario(o->out, scenario);
      spdlog::info("fly: policy={} seed={} path={} m segments={} sampling={} m h={} m link={}",
                   spec.text, scenario.mission.seed, mission.plan().trajectory->length_m(),
                   mission.plan().segments, mission.plan().sample_spacing_m, scenario.uav.altitude_m,
                   o->exact || !scenario.radio_map.enabled ? "exact" : "radio map");

      const auto t0 = std::chrono::steady_clock::now();
      MissionRun run = run_mission(mission, *policy, reward, *sampler, true);
      run.policy = spec.text;
      const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

      client::write_segments_csv(o->out + "/segments.csv", run);
      client::write_samples_csv(o->out + "/samples.csv", run.samples);
      nlohmann::json summary = client::mission_summary_json(run, scenario);
      summary["compute_s"] = elapsed_s;
      client::write_json_file(o->out + "/summary.json", summary);
      const MissionSummary& s = run.summary;
      spdlog::info("fly: T_tr={:.1f} s mean_speed={:.2f} m/s P={:.1f} W E={:.0f} J T_D={:.1f} s "
                   "HO={} ({:.3f}/s, {:.2f}/km) in {:.3f} s",
                   s.travel_time_s, s.mean_speed_mps, s.mean_power_W, s.energy_J, s.disconnected_s,
                   s.handovers, s.ho_rate_per_s, s.ho_rate_per_km, elapsed_s);
      if (o->plot) {
        const Grid grid = background_grid(world);
        if (!plot_trajectory(grid, world.link_model().cells(), o->out, "samples.csv", run.samples,
                             "Mission path, policy " + spec.text)) {
          throw std::runtime_error("trajectory.png failed (see above); the CSV and JSON are written");
        }
      }
      spdlog::info("fly: wrote {}/{{segments.csv,samples.csv,summary.json{}}}", o->out,
                   o->plot ? ",trajectory.png" : "");
    });
  });
}

}  // namespace skylink::cli
