#include "skylink/agent/agent_app.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>

#include "skylink/agent/agent_logger.hpp"
#include "skylink/agent/fleet_outputs.hpp"
#include "skylink/agent/progress_line.hpp"
#include "skylink/agent/uav_ids.hpp"
#include "skylink/client/scenario_arg.hpp"
#include "skylink/common/field_error.hpp"
#include "skylink/config/validate_scenario.hpp"
#include "skylink/mission/objective.hpp"

namespace skylink::agent {
namespace {

FieldErrors check_args(const AgentArgs& args) {
  FieldErrors errors;
  if (!(std::isfinite(args.timeout_s) && args.timeout_s > 0.0)) {
    errors.push_back({"--timeout-s", std::to_string(args.timeout_s), "> 0 s"});
  }
  if (args.domain > 232) {
    errors.push_back({"--domain", std::to_string(args.domain), "0..232 (default port mapping)"});
  }
  if (args.out.empty()) errors.push_back({"--out", "", "an output folder"});
  if (args.delivery != "per-uav" && args.delivery != "batch") {
    errors.push_back({"--delivery", args.delivery, "per-uav or batch"});
  }
  if (args.batch_id && args.delivery != "batch") {
    errors.push_back({"--batch-id", std::to_string(*args.batch_id), "only with --delivery batch"});
  }
  if (args.batch_id && *args.batch_id == 0) {
    errors.push_back({"--batch-id", "0", "1..4294967295 (0 is the per-UAV topics)"});
  }
  return errors;
}

int exit_code_of(const FleetOutcome& outcome) {
  if (outcome.interrupted) return kExitSignalBase + outcome.signal;
  if (!outcome.timed_out.empty()) return kExitTimedOut;
  if (!outcome.failed.empty()) return kExitUavsFailed;
  return kExitOk;
}

int fly(const AgentArgs& args, const std::function<void(FleetAgent*)>& on_fleet) {
  FieldErrors errors = check_args(args);
  std::vector<std::uint32_t> ids;
  try {
    ids = parse_uav_ids(args.uavs);
  } catch (const InputError& e) {
    errors.insert(errors.end(), e.errors().begin(), e.errors().end());
  }
  Scenario scenario = client::load_scenario_arg(args.config);
  apply_learning_overrides(scenario.learning, args.learning);
  const FieldErrors scenario_errors = validate_scenario(scenario);  // the overrides too
  errors.insert(errors.end(), scenario_errors.begin(), scenario_errors.end());
  PolicySpec policy;
  try {
    policy = parse_policy_spec(args.policy);
  } catch (const InputError& e) {
    errors.insert(errors.end(), e.errors().begin(), e.errors().end());
  }
  const ResolvedSecurity security = resolve_security(args.security, errors);
  if (!errors.empty()) throw InputError(std::move(errors));

  const AgentProfile profile = make_agent_profile(scenario, policy);
  FleetConfig config;
  config.uav_ids = std::move(ids);
  config.seed_base = args.seed_base.value_or(scenario.mission.seed);
  config.participant.domain_id = args.domain;
  config.participant.qos_file = args.qos_file;
  config.participant.partition = args.partition;
  config.participant.overrides.udp_only = args.udp_only;
  if (args.keep_commands) {
    config.participant.overrides.command_history = std::max(1, profile.scenario.mission.segments);
    config.participant.overrides.command_history_uavs =
        static_cast<std::int32_t>(config.uav_ids.size());
  }
  config.participant.name = args.identity;
  config.participant.security = security.config;
  config.timeout_s = args.timeout_s;
  config.batch_id = args.delivery == "batch" ? effective_batch_id(args) : 0;

  agent_logger()->info("{}", security_summary(security, config.participant.domain_id));
  if (config.batch_id != 0) {
    agent_logger()->info("uavs={}: batched delivery, batch_id={}", format_uav_ids(config.uav_ids),
                         config.batch_id);
  }
  FleetAgent fleet(profile, config);
  if (on_fleet) on_fleet(&fleet);
  struct Release {  // on_fleet(nullptr) on every way out
    const std::function<void(FleetAgent*)>& f;
    ~Release() {
      if (f) f(nullptr);
    }
  } release{on_fleet};

  fleet.start();
  std::optional<ProgressLine> line;
  if (args.progress) line.emplace();
  const FleetOutcome outcome = fleet.run([&](const FleetProgress& p) {
    if (line) line->update(p);
  });
  if (line) line->finish();

  const std::vector<UavResult> results = fleet.results();
  write_fleet_outputs(args.out, results, profile, config);
  const auto log = agent_logger();
  std::vector<MissionSummary> done;
  for (const UavResult& r : results) {
    if (r.state == UavState::done) done.push_back(r.run.summary);
  }
  const IndicatorMeans means = mean_indicators(done);
  log->info(
      "uavs={} policy={}: done={} failed={}; mean over done T_tr={:.1f} s P={:.1f} W "
      "T_D={:.1f} s HO_rate={:.4f}/s; wrote {}/{{fleet.csv,fleet.json,uav-<id>/}}",
      format_uav_ids(config.uav_ids), profile.policy.text, outcome.done.size(),
      outcome.failed.size(), means.travel_time_s, means.mean_power_W, means.disconnected_s,
      means.ho_rate_per_s, args.out);
  // A service that died and was replaced (restarted, or a standby) shows as a long wait.
  const auto longest =
      std::max_element(results.begin(), results.end(), [](const UavResult& a, const UavResult& b) {
        return a.longest_kpi_gap_s < b.longest_kpi_gap_s;
      });
  const FleetCounters counters = fleet.counters();
  if (longest != results.end() && counters.resumes > 0) {
    log->info(
        "uavs={}: {} flights taken over by a new service; the longest wait for a KPI was "
        "{:.3f} s (uav {}, segment {})",
        format_uav_ids(config.uav_ids), counters.resumes, longest->longest_kpi_gap_s,
        longest->uav_id, longest->longest_gap_segment);
  }
  if (outcome.interrupted) {
    log->warn("uavs={}: stopped by signal {} before they finished", format_uav_ids(outcome.failed),
              outcome.signal);
  } else if (!outcome.timed_out.empty()) {
    log->error(
        "uavs={}: gave up after {} s without an answer from the service (is skylink-netsvc "
        "running on domain {}?)",
        format_uav_ids(outcome.timed_out), args.timeout_s, args.domain);
  }
  if (!outcome.interrupted && outcome.failed.size() > outcome.timed_out.size()) {
    std::vector<std::uint32_t> others;
    for (const std::uint32_t id : outcome.failed) {
      if (std::find(outcome.timed_out.begin(), outcome.timed_out.end(), id) ==
          outcome.timed_out.end()) {
        others.push_back(id);
      }
    }
    log->error("uavs={}: did not finish (rejected, expired or broken off; see fleet.csv)",
               format_uav_ids(others));
  }
  return exit_code_of(outcome);
}

}  // namespace

std::uint32_t effective_batch_id(const AgentArgs& args) {
  if (args.batch_id) return *args.batch_id;
  return static_cast<std::uint32_t>(::getpid());
}

void add_agent_options(CLI::App& app, AgentArgs& a) {
  app.add_option("--uavs", a.uavs, "UAV ids this process hosts: 1-500 or 1-10,20,30-40")
      ->required();
  app.add_option("--config", a.config, "Scenario YAML (default: the paper's scenario)");
  app.add_option("--policy", a.policy, "ucb | random | fixed:V | swucb | ducb | thompson")
      ->capture_default_str();
  app.add_option("--seed-base", a.seed_base,
                 "rd_seed of the smallest id of --uavs; the i-th next id flies seed-base + i "
                 "(default: mission.seed of the scenario)");
  app.add_option("--beta-v", a.learning.beta_v, "Override learning.beta_v");
  app.add_option("--beta-d", a.learning.beta_d, "Override learning.beta_d");
  app.add_option("--beta-h", a.learning.beta_h, "Override learning.beta_h");
  app.add_option("--beta-p", a.learning.beta_p, "Override learning.beta_p");
  app.add_option("--c", a.learning.c, "Override learning.c (UCB exploration)");
  app.add_option("--domain", a.domain, "DDS domain id")->capture_default_str();
  app.add_option("--qos-file", a.qos_file, "Fast DDS QoS profiles XML (default: compiled in)");
  app.add_option("--partition", a.partition, "DDS partition (default: none)");
  app.add_option("--identity", a.identity,
                 "Participant name; the identity a service with service.uav_id_owners "
                 "allocates uav_ids to")
      ->capture_default_str()
      ->check([](const std::string& name) {
        return name.empty() || name.size() > 255 ? "an identity of 1 to 255 characters"
                                                 : std::string();
      });
  app.add_flag("--udp-only", a.udp_only, "UDPv4 only, no shared memory (default: both)");
  app.add_flag("--keep-commands", a.keep_commands,
               "Keep each flight's commands (TRANSIENT_LOCAL) so that a skylink-netsvc with "
               "--resume flies them again after a restart; needed with such a service");
  add_security_options(app, a.security, "agents-fleet");
  app.add_option("--out", a.out, "Output folder")->required();
  app.add_option("--timeout-s", a.timeout_s,
                 "Give a UAV up after this long without a word from the service")
      ->capture_default_str();
  app.add_flag("--progress", a.progress, "Live one-line progress on stderr");
  app.add_option("--delivery", a.delivery,
                 "per-uav: one KPI and one command sample per UAV and segment; batch: one "
                 "sample per round for all of this process's UAVs (docs/dds.md)")
      ->capture_default_str();
  app.add_option("--batch-id", a.batch_id,
                 "With --delivery batch: the batch_id the UAVs register with, 1..4294967295 "
                 "(default: the process id)");
}

int run_agent(const AgentArgs& args, const std::function<void(FleetAgent*)>& on_fleet) {
  const auto log = agent_logger();
  try {
    return fly(args, on_fleet);
  } catch (const InputError& e) {
    log->error("agent: {} bad input field(s):", e.errors().size());
    for (const auto& error : e.errors()) log->error("  {}", error.to_string());
    return kExitBadInput;
  } catch (const std::exception& e) {
    log->error("agent: {}", e.what());
    return kExitError;
  }
}

}  // namespace skylink::agent
