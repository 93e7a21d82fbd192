#include "skylink/monitor/monitor_options.hpp"

#include <fmt/format.h>

#include <cmath>

#include "skylink/monitor/commands.hpp"

namespace skylink::monitor {

void check_kpi_budget(double kpi_budget_per_s, FieldErrors& errors) {
  if (!(std::isfinite(kpi_budget_per_s) && kpi_budget_per_s >= 0.0 && kpi_budget_per_s <= 1e6)) {
    errors.push_back({"--kpi-budget", fmt::format("{}", kpi_budget_per_s),
                      "[0, 1000000] KPIs/s (0 = every KPI)"});
  }
}

void add_monitor_options(CLI::App& app, MonitorArgs& args) {
  app.add_option("--domain", args.domain, "DDS domain id of the fleet")->capture_default_str();
  app.add_option("--partition", args.partition, "DDS partition of the fleet (default: none)");
  app.add_option("--qos-file", args.qos_file, "Fast DDS QoS profiles XML (default: compiled in)");
  app.add_flag("--udp-only", args.udp_only, "UDPv4 only, no shared memory (default: both)");
  app.add_option("--fleet-size", args.fleet_size,
                 "UAVs the monitor's readers hold, 1..1000000 (default: the QoS profiles' 10,000)");
  agent::add_security_options(app, args.security, "monitor");
}

dds::ParticipantConfig participant_config(const MonitorArgs& args, FieldErrors& errors,
                                          std::string& security_line) {
  if (args.domain > 232) {
    errors.push_back({"--domain", std::to_string(args.domain), "0..232 (default port mapping)"});
  }
  if (args.fleet_size && (*args.fleet_size < 1 || *args.fleet_size > 1000000)) {
    errors.push_back({"--fleet-size", std::to_string(*args.fleet_size), "1..1000000"});
  }
  const agent::ResolvedSecurity security = agent::resolve_security(args.security, errors);
  dds::ParticipantConfig config;
  config.domain_id = args.domain;
  config.partition = args.partition;
  config.qos_file = args.qos_file;
  config.name = "skylink-monitor";
  config.overrides.udp_only = args.udp_only;
  config.overrides.fleet_size = args.fleet_size;
  config.security = security.config;
  security_line = agent::security_summary(security, args.domain);
  return config;
}

}  // namespace skylink::monitor
