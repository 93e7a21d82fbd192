#include "skylink/netsvc/service_config.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <thread>
#include <vector>

#include "skylink/config/validate_scenario.hpp"
#include "skylink/dds/uav_id_filter.hpp"

namespace skylink::netsvc {

namespace {

constexpr const char* kSection = "service";
const std::vector<std::string> kKeys{"domain_id",
                                     "qos_file",
                                     "partition",
                                     "shard_uav_ids",
                                     "udp_only",
                                     "clock",
                                     "role",
                                     "resume",
                                     "time_scale",
                                     "command_deadline_s",
                                     "done_linger_s",
                                     "worker_threads",
                                     "max_uavs",
                                     "summary_period_s",
                                     "metrics_listen",
                                     "max_path_vertices",
                                     "max_segment_samples",
                                     "altitudes_m",
                                     "max_uavs_per_participant",
                                     "max_live_path_vertices",
                                     "uav_id_owners",
                                     "security"};

// "host:port" with a non-empty host and a port of 0..65535.
bool is_listen_address(const std::string& text) {
  const std::size_t colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size()) return false;
  const std::string port = text.substr(colon + 1);
  if (port.size() > 5 || port.find_first_not_of("0123456789") != std::string::npos) return false;
  return std::stoi(port) <= 65535;
}

std::string field(const std::string& key) {
  return std::string(kSection) + "." + key;
}

std::string joined_keys() {
  std::string text;
  for (const std::string& key : kKeys) text += (text.empty() ? "" : ", ") + key;
  return text;
}

std::string scalar_text(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  std::ostringstream out;
  out << YAML::Dump(node);
  return out.str();
}

// Reads one scalar of type T; an error names the key, the text and `expected`.
template <class T>
bool read_scalar(const YAML::Node& node, const std::string& key, const std::string& expected,
                 T& out, FieldErrors& errors) {
  if (!node.IsScalar()) {
    errors.push_back({field(key), scalar_text(node), expected});
    return false;
  }
  try {
    out = node.as<T>();
    return true;
  } catch (const YAML::Exception&) {
    errors.push_back({field(key), node.Scalar(), expected});
    return false;
  }
}

template <class Int>
void read_integer(const YAML::Node& node, const std::string& key, long long lo, long long hi,
                  Int& out, FieldErrors& errors) {
  const std::string allowed = fmt::format("an integer in [{}, {}]", lo, hi);
  long long value = 0;
  if (!read_scalar(node, key, allowed, value, errors)) return;
  if (value < lo || value > hi) {
    errors.push_back({field(key), node.Scalar(), allowed});
    return;
  }
  out = static_cast<Int>(value);
}

// A sequence of numbers (or null for none); an error names the key or the element.
void read_numbers(const YAML::Node& node, const std::string& key, std::vector<double>& out,
                  FieldErrors& errors) {
  if (node.IsNull()) {
    out.clear();
    return;
  }
  if (!node.IsSequence()) {
    errors.push_back({field(key), scalar_text(node), "a list of numbers, e.g. [150, 120]"});
    return;
  }
  std::vector<double> values;
  bool ok = true;
  for (std::size_t i = 0; i < node.size(); ++i) {
    double value = 0.0;
    ok = read_scalar(node[i], fmt::format("{}[{}]", key, i), "a number", value, errors) && ok;
    values.push_back(value);
  }
  if (ok) out = std::move(values);
}

// A map identity -> "ranges" (or null / {} for none); an error names the key or the entry.
void read_owners(const YAML::Node& node, const std::string& key, std::vector<UavIdAllocation>& out,
                 FieldErrors& errors) {
  if (node.IsNull()) {
    out.clear();
    return;
  }
  if (!node.IsMap()) {
    errors.push_back(
        {field(key), scalar_text(node), "a map identity: \"uav_ids\", e.g. {fleet-a: \"1-5000\"}"});
    return;
  }
  std::vector<UavIdAllocation> allocations;
  bool ok = true;
  for (const auto& entry : node) {
    UavIdAllocation a;
    a.identity = entry.first.Scalar();
    ok = read_scalar(entry.second, key + "." + a.identity, "ids or ranges, e.g. \"1-5000,7000\"",
                     a.uav_ids, errors) &&
         ok;
    allocations.push_back(std::move(a));
  }
  if (ok) out = std::move(allocations);
}

std::string* security_path(dds::SecurityFiles& f, const std::string& key) {
  for (const dds::SecurityFileField& field : dds::kSecurityFileFields) {
    if (key == field.name) return &(f.*field.member);
  }
  return nullptr;
}

// The `security:` map: `enabled` and the six file paths; an error names security.<key>.
void read_security(const YAML::Node& node, dds::SecurityConfig& out, FieldErrors& errors) {
  if (node.IsNull()) return;
  if (!node.IsMap()) {
    errors.push_back({field("security"), scalar_text(node),
                      "a map with enabled and the six file paths (deploy/config/netsvc.yaml)"});
    return;
  }
  for (const auto& entry : node) {
    const std::string key = entry.first.Scalar();
    const std::string name = "security." + key;
    if (key == "enabled") {
      read_scalar(entry.second, name, "true or false", out.enabled, errors);
    } else if (std::string* path = security_path(out.files, key)) {
      if (entry.second.IsNull()) {
        path->clear();
      } else {
        read_scalar(entry.second, name, "a file path", *path, errors);
      }
    } else {
      std::string keys = "enabled";
      for (const dds::SecurityFileField& f : dds::kSecurityFileFields)
        keys += std::string(", ") + f.name;
      errors.push_back({field(name), "(unknown key)", "one of " + keys});
    }
  }
}

void read_key(const std::string& key, const YAML::Node& node, ServiceConfig& c,
              FieldErrors& errors) {
  if (key == "domain_id") {
    read_integer(node, key, 0, kMaxDomainId, c.domain_id, errors);
  } else if (key == "qos_file") {
    if (node.IsNull()) {
      c.qos_file.clear();
    } else {
      read_scalar(node, key, "a file path, or \"\" for the embedded profiles", c.qos_file, errors);
    }
  } else if (key == "partition") {
    if (node.IsNull()) {
      c.partition.clear();
    } else {
      read_scalar(node, key, "a partition name, or \"\" for the default", c.partition, errors);
    }
  } else if (key == "shard_uav_ids") {
    if (node.IsNull()) {
      c.shard_uav_ids.clear();
    } else {
      read_scalar(node, key, "uav_id ranges such as \"1-5000\", or \"\" for all", c.shard_uav_ids,
                  errors);
    }
  } else if (key == "udp_only") {
    read_scalar(node, key, "true or false", c.udp_only, errors);
  } else if (key == "clock") {
    std::string text;
    if (!read_scalar(node, key, "lockstep or realtime", text, errors)) return;
    if (text == "lockstep") {
      c.clock = ClockMode::lockstep;
    } else if (text == "realtime") {
      c.clock = ClockMode::realtime;
    } else {
      errors.push_back({field(key), text, "lockstep or realtime"});
    }
  } else if (key == "resume") {
    read_scalar(node, key, "true or false", c.resume, errors);
  } else if (key == "role") {
    std::string text;
    if (!read_scalar(node, key, "primary or standby", text, errors)) return;
    if (text == "primary") {
      c.role = ServiceRole::primary;
    } else if (text == "standby") {
      c.role = ServiceRole::standby;
    } else {
      errors.push_back({field(key), text, "primary or standby"});
    }
  } else if (key == "time_scale") {
    read_scalar(node, key, "a number", c.time_scale, errors);
  } else if (key == "command_deadline_s") {
    read_scalar(node, key, "a number of seconds", c.command_deadline_s, errors);
  } else if (key == "done_linger_s") {
    read_scalar(node, key, "a number of seconds", c.done_linger_s, errors);
  } else if (key == "worker_threads") {
    read_integer(node, key, 0, kMaxWorkerThreads, c.worker_threads, errors);
  } else if (key == "max_uavs") {
    read_integer(node, key, 1, kMaxUavs, c.max_uavs, errors);
  } else if (key == "summary_period_s") {
    read_scalar(node, key, "a number of seconds", c.summary_period_s, errors);
  } else if (key == "metrics_listen") {
    if (node.IsNull()) {
      c.metrics_listen.clear();
    } else {
      read_scalar(node, key, "ADDRESS:PORT, or \"\" for none", c.metrics_listen, errors);
    }
  } else if (key == "max_path_vertices") {
    read_integer(node, key, kMinPathVertices, kMaxPathVertices, c.max_path_vertices, errors);
  } else if (key == "max_segment_samples") {
    read_integer(node, key, 1, kMaxSegmentSamples, c.max_segment_samples, errors);
  } else if (key == "altitudes_m") {
    read_numbers(node, key, c.altitudes_m, errors);
  } else if (key == "uav_id_owners") {
    read_owners(node, key, c.uav_id_owners, errors);
  } else if (key == "security") {
    read_security(node, c.security, errors);
  } else if (key == "max_uavs_per_participant") {
    read_integer(node, key, 0, kMaxUavs, c.max_uavs_per_participant, errors);
  } else if (key == "max_live_path_vertices") {
    read_integer(node, key, 0, static_cast<long long>(kMaxLivePathVertices),
                 c.max_live_path_vertices, errors);
  } else {
    errors.push_back({field(key), "(unknown key)", "one of " + joined_keys()});
  }
}

// lo < value <= hi (open_lo) or lo <= value <= hi, and finite.
void check_range(const std::string& key, double value, double lo, double hi, bool open_lo,
                 FieldErrors& errors) {
  const bool ok = std::isfinite(value) && (open_lo ? value > lo : value >= lo) && value <= hi;
  if (!ok) {
    errors.push_back({field(key), fmt::format("{}", value),
                      fmt::format("{}{}, {}]", open_lo ? "(" : "[", lo, hi)});
  }
}

}  // namespace

const char* role_name(ServiceRole role) {
  return role == ServiceRole::primary ? "primary" : "standby";
}

const char* clock_name(ClockMode clock) {
  return clock == ClockMode::lockstep ? "lockstep" : "realtime";
}

FieldErrors validate_service_config(const ServiceConfig& c) {
  FieldErrors errors;
  if (c.domain_id > kMaxDomainId) {
    errors.push_back({field("domain_id"), std::to_string(c.domain_id),
                      fmt::format("[0, {}] (default RTPS port mapping)", kMaxDomainId)});
  }
  if (!c.qos_file.empty() && !std::ifstream(c.qos_file).good()) {
    errors.push_back({field("qos_file"), c.qos_file, "a readable Fast DDS profiles file, or \"\""});
  }
  if (!c.shard_uav_ids.empty()) {
    try {
      const std::vector<dds::UavIdRange> ranges = dds::parse_uav_id_ranges(c.shard_uav_ids);
      if (ranges.size() > dds::kMaxUavIdRanges) throw std::invalid_argument("too many ranges");
    } catch (const std::invalid_argument&) {
      errors.push_back({field("shard_uav_ids"), c.shard_uav_ids,
                        fmt::format("comma-separated ids or ranges first-last (first <= last), at "
                                    "most {}, e.g. \"1-5000\"; or \"\" for all",
                                    dds::kMaxUavIdRanges)});
    }
  }
  check_range("time_scale", c.time_scale, 0.0, kMaxTimeScale, true, errors);
  check_range("command_deadline_s", c.command_deadline_s, 0.0, kMaxDuration_s, true, errors);
  check_range("done_linger_s", c.done_linger_s, 0.0, kMaxDuration_s, false, errors);
  if (c.worker_threads < 0 || c.worker_threads > kMaxWorkerThreads) {
    errors.push_back({field("worker_threads"), std::to_string(c.worker_threads),
                      fmt::format("[0, {}] (0 = one per core)", kMaxWorkerThreads)});
  }
  if (c.max_uavs < 1 || c.max_uavs > kMaxUavs) {
    errors.push_back(
        {field("max_uavs"), std::to_string(c.max_uavs), fmt::format("[1, {}]", kMaxUavs)});
  }
  check_range("summary_period_s", c.summary_period_s, 0.0, kMaxDuration_s, false, errors);
  if (!c.metrics_listen.empty() && !is_listen_address(c.metrics_listen)) {
    errors.push_back({field("metrics_listen"), c.metrics_listen,
                      "ADDRESS:PORT with a port of 0..65535 (0 = any free one), e.g. "
                      "127.0.0.1:9464, or \"\" for none"});
  }
  if (c.max_path_vertices < kMinPathVertices || c.max_path_vertices > kMaxPathVertices) {
    errors.push_back({field("max_path_vertices"), std::to_string(c.max_path_vertices),
                      fmt::format("[{}, {}]", kMinPathVertices, kMaxPathVertices)});
  }
  if (c.max_segment_samples < 1 || c.max_segment_samples > kMaxSegmentSamples) {
    errors.push_back({field("max_segment_samples"), std::to_string(c.max_segment_samples),
                      fmt::format("[1, {}]", kMaxSegmentSamples)});
  }
  if (c.max_uavs_per_participant < 0 || c.max_uavs_per_participant > c.max_uavs) {
    errors.push_back({field("max_uavs_per_participant"), std::to_string(c.max_uavs_per_participant),
                      fmt::format("[0, max_uavs = {}] (0 = max_uavs)", c.max_uavs)});
  }
  if (c.max_live_path_vertices > kMaxLivePathVertices) {
    errors.push_back({field("max_live_path_vertices"), std::to_string(c.max_live_path_vertices),
                      fmt::format("[0, {}] (0 = no bound)", kMaxLivePathVertices)});
  }
  for (FieldError& e : validate_uav_id_owners(c.uav_id_owners)) errors.push_back(std::move(e));
  if (c.security.enabled) {
    // With security, uav_id_owners identities are certificate subjects (participant_directory).
    for (const UavIdAllocation& a : c.uav_id_owners) {
      try {
        dds::subject_guid_bits(a.identity);
      } catch (const std::invalid_argument& e) {
        errors.push_back({field("uav_id_owners." + a.identity), a.identity,
                          std::string("with security on, a certificate subject in RFC 2253 "
                                      "such as \"CN=agents-a,O=Skylink\" (") +
                              e.what() + ")"});
      }
    }
    try {
      dds::check_security_files(c.security.files);
    } catch (const dds::SecurityError& e) {
      for (const dds::SecurityFileError& f : e.errors()) {
        errors.push_back({field("security." + f.field), f.path.empty() ? "\"\"" : f.path,
                          dds::security_file_requirement(f.field, c.security.files) +
                              " (found: " + f.problem + ")"});
      }
    }
  }
  if (c.altitudes_m.size() > kMaxAltitudes) {
    errors.push_back({field("altitudes_m"), fmt::format("{} altitudes", c.altitudes_m.size()),
                      fmt::format("at most {} (one radio map each)", kMaxAltitudes)});
  }
  for (auto it = c.altitudes_m.begin(); it != c.altitudes_m.end(); ++it) {
    const std::string key = fmt::format("altitudes_m[{}]", it - c.altitudes_m.begin());
    if (!(std::isfinite(*it) && *it > kMinAltitude_m && *it <= kMaxAltitude_m)) {
      errors.push_back(
          {field(key), fmt::format("{}", *it),
           fmt::format("({}, {}] (TR 36.777 UMa-AV)", kMinAltitude_m, kMaxAltitude_m)});
    } else if (std::find(c.altitudes_m.begin(), it, *it) != it) {
      errors.push_back({field(key), fmt::format("{}", *it), "an altitude not listed before"});
    }
  }
  return errors;
}

ServiceConfigLoad parse_service_config_text(const std::string& yaml_text,
                                            const ServiceConfig& defaults) {
  ServiceConfigLoad load;
  load.config = defaults;
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    load.errors.push_back({"service config", "unparsable YAML", e.what()});
    return load;
  }
  if (root.IsNull()) return load;
  if (!root.IsMap()) {
    load.errors.push_back({"service config", scalar_text(root), "a map with one key: service"});
    return load;
  }
  for (const auto& entry : root) {
    const std::string key = entry.first.as<std::string>();
    if (key != kSection) {
      load.errors.push_back({key, "(unknown key)", "service (the only top-level key)"});
      continue;
    }
    const YAML::Node& section = entry.second;
    if (section.IsNull()) continue;
    if (!section.IsMap()) {
      load.errors.push_back({kSection, scalar_text(section), "a map of service keys"});
      continue;
    }
    for (const auto& item : section) {
      read_key(item.first.as<std::string>(), item.second, load.config, load.errors);
    }
  }
  return load;
}

ServiceConfigLoad load_service_config_file(const std::string& path, const ServiceConfig& defaults) {
  std::ifstream in(path);
  if (!in) {
    ServiceConfigLoad load;
    load.config = defaults;
    load.errors.push_back({"--service-config", path, "a readable YAML file"});
    return load;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse_service_config_text(text.str(), defaults);
}

int effective_worker_threads(const ServiceConfig& config) {
  if (config.worker_threads > 0) return config.worker_threads;
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

bool effective_udp_only(const ServiceConfig& config) {
  return config.udp_only || config.resume;
}

std::string service_config_to_yaml(const ServiceConfig& c) {
  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << kSection << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "domain_id" << YAML::Value << c.domain_id;
  out << YAML::Key << "qos_file" << YAML::Value << YAML::DoubleQuoted << c.qos_file;
  out << YAML::Key << "partition" << YAML::Value << YAML::DoubleQuoted << c.partition;
  out << YAML::Key << "shard_uav_ids" << YAML::Value << YAML::DoubleQuoted << c.shard_uav_ids;
  out << YAML::Key << "udp_only" << YAML::Value << c.udp_only;
  out << YAML::Key << "clock" << YAML::Value << clock_name(c.clock);
  out << YAML::Key << "role" << YAML::Value << role_name(c.role);
  out << YAML::Key << "resume" << YAML::Value << c.resume;
  out << YAML::Key << "time_scale" << YAML::Value << fmt::format("{}", c.time_scale);
  out << YAML::Key << "command_deadline_s" << YAML::Value
      << fmt::format("{}", c.command_deadline_s);
  out << YAML::Key << "done_linger_s" << YAML::Value << fmt::format("{}", c.done_linger_s);
  out << YAML::Key << "worker_threads" << YAML::Value << c.worker_threads;
  out << YAML::Key << "max_uavs" << YAML::Value << c.max_uavs;
  out << YAML::Key << "summary_period_s" << YAML::Value << fmt::format("{}", c.summary_period_s);
  out << YAML::Key << "metrics_listen" << YAML::Value << YAML::DoubleQuoted << c.metrics_listen;
  out << YAML::Key << "max_path_vertices" << YAML::Value << c.max_path_vertices;
  out << YAML::Key << "max_segment_samples" << YAML::Value << c.max_segment_samples;
  out << YAML::Key << "altitudes_m" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const double h : c.altitudes_m) out << fmt::format("{}", h);
  out << YAML::EndSeq;
  out << YAML::Key << "max_uavs_per_participant" << YAML::Value << c.max_uavs_per_participant;
  out << YAML::Key << "max_live_path_vertices" << YAML::Value << c.max_live_path_vertices;
  out << YAML::Key << "uav_id_owners" << YAML::Value << YAML::BeginMap;
  for (const UavIdAllocation& a : c.uav_id_owners) {
    out << YAML::Key << a.identity << YAML::Value << YAML::DoubleQuoted << a.uav_ids;
  }
  out << YAML::EndMap;
  out << YAML::Key << "security" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "enabled" << YAML::Value << c.security.enabled;
  for (const dds::SecurityFileField& f : dds::kSecurityFileFields) {
    out << YAML::Key << f.name << YAML::Value << YAML::DoubleQuoted << c.security.files.*f.member;
  }
  out << YAML::EndMap;
  out << YAML::EndMap << YAML::EndMap;
  return out.c_str();
}

std::vector<double> radio_map_altitudes_m(const NetsvcConfig& config) {
  if (!config.scenario.radio_map.enabled) return {};
  if (config.service.altitudes_m.empty()) return {config.scenario.uav.altitude_m};
  return config.service.altitudes_m;
}

}  // namespace skylink::netsvc
