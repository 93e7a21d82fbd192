// skylink sweep: one parameter (learning or scenario) over a list of values, N runs per
// value, every policy on the same trajectories (paper Fig. 3-6).
#include <spdlog/spdlog.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "commands.hpp"
#include "option_checks.hpp"
#include "skylink/client/output_files.hpp"
#include "skylink/client/progress_bar.hpp"
#include "skylink/client/scenario_arg.hpp"
#include "skylink/common/csv.hpp"
#include "skylink/config/validate_scenario.hpp"
#include "sweep_plot.hpp"

namespace skylink::cli {
namespace {

struct SweepOptions {
  std::string config;
  std::string param;
  std::vector<double> values;
  std::size_t runs = 100;
  std::vector<double> weights;  // empty: learning.objective_weights
  std::string policies = "ucb";
  unsigned threads = 0;
  std::string out;
  bool plot = true;
  bool exact = false;
};

void write_sweep_csv(const SweepResult& result, const std::string& path) {
  std::ofstream out(path);
  out << "param,value,policy,runs";
  for (const char* pi : {"speed_mps", "travel_time_s", "mean_power_W", "disconnected_s",
                         "ho_rate_per_s", "ho_rate_per_km", "energy_J"}) {
    out << ',' << pi << "_mean," << pi << "_ci95";
  }
  out << ",f,f_lo,f_hi";
  // The a3 handover model's events (0 with the ideal model), after the paper's columns.
  for (const char* pi : {"ho_failures", "rlfs", "ping_pongs", "interruption_s"}) {
    out << ',' << pi << "_mean," << pi << "_ci95";
  }
  out << '\n';
  for (const SweepRow& r : result.rows) {
    out << result.spec.param << ',' << format_number(r.value) << ',' << r.policy << ','
        << result.spec.runs;
    for (const Stat* s : {&r.speed_mps, &r.travel_time_s, &r.mean_power_W, &r.disconnected_s,
                          &r.ho_rate_per_s, &r.ho_rate_per_km, &r.energy_J}) {
      out << ',' << format_number(s->mean) << ',' << format_number(s->ci95);
    }
    out << ',' << format_number(r.f) << ',' << format_number(r.f_lo) << ','
        << format_number(r.f_hi);
    for (const Stat* s : {&r.ho_failures, &r.rlfs, &r.ping_pongs, &r.interruption_s}) {
      out << ',' << format_number(s->mean) << ',' << format_number(s->ci95);
    }
    out << '\n';
  }
  if (!out) throw std::runtime_error("cannot write " + path);
}

// One row per mission: the values behind every mean of sweep.csv.
void write_runs_csv(const SweepResult& result, const std::string& path) {
  std::ofstream out(path);
  out << "param,value,policy,run,seed,travel_time_s,mean_speed_mps,mean_power_W,energy_J,"
         "disconnected_s,handovers,ho_rate_per_s,ho_rate_per_km,ho_failures,rlfs,ping_pongs,"
         "interruption_s\n";
  for (const SweepRun& r : result.runs) {
    const MissionSummary& m = r.summary;
    out << result.spec.param << ',' << format_number(r.value) << ',' << r.policy << ',' << r.run
        << ',' << r.seed << ',' << format_number(m.travel_time_s) << ','
        << format_number(m.mean_speed_mps) << ',' << format_number(m.mean_power_W) << ','
        << format_number(m.energy_J) << ',' << format_number(m.disconnected_s) << ',' << m.handovers
        << ',' << format_number(m.ho_rate_per_s) << ',' << format_number(m.ho_rate_per_km) << ','
        << m.ho_failures << ',' << m.rlfs << ',' << m.ping_pongs << ','
        << format_number(m.interruption_s) << '\n';
  }
  if (!out) throw std::runtime_error("cannot write " + path);
}

}  // namespace

void add_sweep_command(CLI::App& app, int& exit_code) {
  auto* cmd =
      app.add_subcommand("sweep", "Sweep one parameter; every policy against the random benchmark");
  auto o = std::make_shared<SweepOptions>();
  cmd->add_option("--config", o->config, "Scenario YAML (default: the paper's scenario)");
  cmd->add_option("--param", o->param,
                  "beta_v | beta_h | beta_d | beta_p | beta_hof | beta_pp | c, or a scenario key: "
                  "uav.altitude_m, "
                  "uav.v_max_mps, uav.v_step_mps, link.handover_hysteresis_dB, "
                  "link.handover.time_to_trigger_s, link.handover.hysteresis_dB, "
                  "link.handover.a3_offset_dB")
      ->required();
  cmd->add_option("--values", o->values, "Comma-separated values")->required()->delimiter(',');
  cmd->add_option("--runs", o->runs, "Missions per value (seeds mission.seed, +1, ...)")
      ->capture_default_str()
      ->check(whole_number());
  cmd->add_option("--weights", o->weights, "a1,a2,a3,a4 of f (default: learning.objective_weights)")
      ->delimiter(',');
  cmd->add_option("--policies", o->policies, "Learners, comma-separated (random is always flown)")
      ->capture_default_str();
  cmd->add_option("--threads", o->threads, "Worker threads (default: every core)");
  cmd->add_option("--out", o->out, "Output folder")->required();
  cmd->add_flag("!--no-plot", o->plot, "Skip sweep.png");
  cmd->add_flag("--exact", o->exact, "Exact link model for every sample (no radio map cache)");
  cmd->callback([o, &exit_code] {
    exit_code = run_command("sweep", [&] {
      const Scenario scenario = client::load_scenario_arg(o->config);
      SweepSpec spec;
      spec.param = o->param;
      spec.values = o->values;
      spec.runs = o->runs;
      spec.threads =
          o->threads > 0 ? o->threads : std::max(1u, std::thread::hardware_concurrency());
      spec.base_seed = scenario.mission.seed;
      spec.exact = o->exact;
      spec.weights = scenario.learning.objective_weights;
      FieldErrors errors;
      if (!o->weights.empty()) {
        if (o->weights.size() != 4) {
          errors.push_back(
              {"--weights", std::to_string(o->weights.size()) + " values", "4 values a1,a2,a3,a4"});
        } else {
          for (std::size_t i = 0; i < 4; ++i) spec.weights[i] = o->weights[i];
        }
      }
      try {
        spec.policies = parse_policy_list(o->policies);
        // Build each learner once up front so that a bad fixed:V fails here, not mid-sweep:
        // on every value's speed set when the parameter changes it.
        std::vector<Scenario> probes{scenario};
        if (spec.param == "uav.v_max_mps" || spec.param == "uav.v_step_mps") {
          probes.clear();
          for (const double v : spec.values) {
            probes.push_back(scenario);
            set_scenario_param(probes.back(), spec.param, v);
          }
        }
        for (const Scenario& s : probes) {
          if (!validate_scenario(s).empty()) continue;  // reported by validate_sweep below
          const MissionPlan probe = make_mission_plan(s, spec.base_seed);
          for (const auto& p : spec.policies) {
            make_policy(p, probe.speeds_mps, s.learning, 1, "--policies");
          }
        }
      } catch (const InputError& e) {
        errors.insert(errors.end(), e.errors().begin(), e.errors().end());
      }
      const FieldErrors sweep_errors = validate_sweep(spec, scenario);
      errors.insert(errors.end(), sweep_errors.begin(), sweep_errors.end());
      if (!errors.empty()) throw InputError(std::move(errors));

      const MissionWorld world(scenario);
      client::ensure_directory(o->out);
      client::write_effective_scenario(o->out, scenario);
      spdlog::info("sweep: {} over {} values x {} runs, policies random+{}, {} threads, {} link",
                   spec.param, spec.values.size(), spec.runs, o->policies, spec.threads,
                   spec.exact || !scenario.radio_map.enabled ? "exact" : "radio map");
      const auto t0 = std::chrono::steady_clock::now();
      client::ProgressBar bar("sweep", spec.runs);
      const SweepResult result =
          run_sweep(world, spec, [&](std::size_t done, std::size_t) { bar.update(done); });
      bar.finish();
      const double elapsed_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      write_sweep_csv(result, o->out + "/sweep.csv");
      write_runs_csv(result, o->out + "/runs.csv");
      for (const SweepRow& r : result.rows) {
        if (r.policy == "random") continue;
        spdlog::info(
            "sweep: {}={} {}: speed={:.2f} m/s T_tr={:.0f} s P={:.1f} W T_D={:.1f} s "
            "R_H={:.4f}/s f={:.4f} [{:.4f}, {:.4f}]",
            spec.param, r.value, r.policy, r.speed_mps.mean, r.travel_time_s.mean,
            r.mean_power_W.mean, r.disconnected_s.mean, r.ho_rate_per_s.mean, r.f, r.f_lo, r.f_hi);
      }
      spdlog::info("sweep: {} missions in {:.1f} s; wrote {}/sweep.csv and runs.csv",
                   result.runs.size(), elapsed_s, o->out);
      if (o->plot && !plot_sweep(result, o->out)) {
        throw std::runtime_error("sweep.png failed (see above); sweep.csv is written");
      }
    });
  });
}

}  // namespace skylink::cli
