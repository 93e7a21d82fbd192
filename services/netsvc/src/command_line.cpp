#include "skylink/netsvc/command_line.hpp"

#include "skylink/config/load_scenario.hpp"
#include "skylink/config/validate_scenario.hpp"

namespace skylink::netsvc {

namespace {

template <class T>
void add_override(CLI::App& app, const std::string& flag, std::optional<T>& target,
                  const std::string& help) {
  app.add_option_function<T>(
      flag, [&target](const T& value) { target = value; }, help);
}

}  // namespace

void add_command_line(CLI::App& app, CommandLine& c) {
  app.add_option("--config", c.scenario_file,
                 "Scenario YAML (network, link, power models); default: the embedded paper "
                 "scenario");
  app.add_option("--service-config", c.service_config_file,
                 "Service YAML with a `service:` section (see deploy/config/netsvc.yaml)");
  app.add_option("--log-level", c.log_level, "trace, debug, info, warn, error or off")
      ->capture_default_str();
  app.add_flag("--print-config", c.print_config,
               "Print the effective scenario and service configuration, then exit");
  add_override(app, "--domain", c.domain_id, "service.domain_id: DDS domain, 0-232 (default 0)");
  add_override(app, "--qos-file", c.qos_file,
               "service.qos_file: Fast DDS profiles XML (default: the embedded profiles)");
  add_override(app, "--partition", c.partition, "service.partition: DDS partition (default none)");
  add_override(app, "--shard", c.shard_uav_ids,
               "service.shard_uav_ids: the uav_ids this shard serves, e.g. 1-5000 (default all)");
  app.add_flag("--udp-only", c.udp_only,
               "service.udp_only: UDPv4 only, no shared memory (default: both)");
  add_override(app, "--clock", c.clock, "service.clock: lockstep (default) or realtime");
  app.add_flag("--standby", c.standby,
               "service.role: standby: follow the shard's flights silently and take them over "
               "when no other service speaks for it (default: primary)");
  app.add_flag("--resume", c.resume,
               "service.resume: fly the agents' kept command histories again after a restart "
               "(agents need --keep-commands; default: off)");
  add_override(app, "--time-scale", c.time_scale,
               "service.time_scale: realtime wall seconds per simulated second (default 1)");
  add_override(app, "--command-deadline", c.command_deadline_s,
               "service.command_deadline_s: silence that expires a UAV, s (default 10)");
  add_override(app, "--done-linger", c.done_linger_s,
               "service.done_linger_s: finished UAVs keep their instances, s (default 5)");
  add_override(app, "--workers", c.worker_threads,
               "service.worker_threads: segment workers, 0 = one per core (default 0)");
  add_override(app, "--max-uavs", c.max_uavs,
               "service.max_uavs: live UAVs at most (default 10000)");
  add_override(app, "--security-dir", c.security_dir,
               "service.security: enable DDS Security with the files of a scripts/make-pki.sh "
               "folder (identity: --security-identity)");
  app.add_option("--security-identity", c.security_identity,
                 "The identity in the --security-dir folder")
      ->capture_default_str();
  add_override(app, "--summary-period", c.summary_period_s,
               "service.summary_period_s: summary line period, s; 0 = none (default 5)");
  add_override(app, "--metrics", c.metrics_listen,
               "service.metrics_listen: serve Prometheus metrics on ADDRESS:PORT/metrics "
               "(default: none)");
}

NetsvcConfig resolve_config(const CommandLine& c) {
  NetsvcConfig config;
  FieldErrors errors;
  try {
    if (!c.scenario_file.empty()) config.scenario = load_valid_scenario(c.scenario_file);
  } catch (const InputError& e) {
    errors.insert(errors.end(), e.errors().begin(), e.errors().end());
  }
  if (c.scenario_file.empty()) {
    const FieldErrors scenario_errors = validate_scenario(config.scenario);
    errors.insert(errors.end(), scenario_errors.begin(), scenario_errors.end());
  }

  ServiceConfig& service = config.service;
  if (!c.service_config_file.empty()) {
    ServiceConfigLoad load = load_service_config_file(c.service_config_file);
    errors.insert(errors.end(), load.errors.begin(), load.errors.end());
    service = load.config;
  }
  if (c.domain_id) service.domain_id = *c.domain_id;
  if (c.qos_file) service.qos_file = *c.qos_file;
  if (c.partition) service.partition = *c.partition;
  if (c.shard_uav_ids) service.shard_uav_ids = *c.shard_uav_ids;
  if (c.udp_only) service.udp_only = true;
  if (c.standby) service.role = ServiceRole::standby;
  if (c.resume) service.resume = true;
  if (c.security_dir) {
    service.security.enabled = true;
    service.security.files = dds::security_files_in(*c.security_dir, c.security_identity);
  }
  if (c.clock) {
    if (*c.clock == "lockstep") {
      service.clock = ClockMode::lockstep;
    } else if (*c.clock == "realtime") {
      service.clock = ClockMode::realtime;
    } else {
      errors.push_back({"--clock", *c.clock, "lockstep or realtime"});
    }
  }
  if (c.time_scale) service.time_scale = *c.time_scale;
  if (c.command_deadline_s) service.command_deadline_s = *c.command_deadline_s;
  if (c.done_linger_s) service.done_linger_s = *c.done_linger_s;
  if (c.worker_threads) service.worker_threads = *c.worker_threads;
  if (c.max_uavs) service.max_uavs = *c.max_uavs;
  if (c.summary_period_s) service.summary_period_s = *c.summary_period_s;
  if (c.metrics_listen) service.metrics_listen = *c.metrics_listen;
  const FieldErrors service_errors = validate_service_config(service);
  errors.insert(errors.end(), service_errors.begin(), service_errors.end());
  if (!errors.empty()) throw InputError(std::move(errors));
  return config;
}

}  // namespace skylink::netsvc
