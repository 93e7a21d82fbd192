// The service section: YAML reading (unknown keys, types), ranges, the example file, the
// effective-config round trip and the command line over the file.
#include "skylink/netsvc/service_config.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "skylink/netsvc/command_line.hpp"

namespace skylink::netsvc {
namespace {

bool has_field(const FieldErrors& errors, const std::string& field) {
  return std::any_of(errors.begin(), errors.end(),
                     [&](const FieldError& e) { return e.field == field; });
}

const FieldError* find_field(const FieldErrors& errors, const std::string& field) {
  const auto it = std::find_if(errors.begin(), errors.end(),
                               [&](const FieldError& e) { return e.field == field; });
  return it == errors.end() ? nullptr : &*it;
}

TEST(ServiceConfig, DefaultsAreValid) {
  const ServiceConfig c;
  EXPECT_TRUE(validate_service_config(c).empty());
  EXPECT_EQ(c.domain_id, 0u);
  EXPECT_EQ(c.clock, ClockMode::lockstep);
  EXPECT_EQ(c.role, ServiceRole::primary);
  EXPECT_FALSE(c.resume);
  EXPECT_EQ(c.command_deadline_s, 10.0);
  EXPECT_EQ(c.done_linger_s, 5.0);
  EXPECT_EQ(c.max_uavs, 10'000);
  EXPECT_EQ(c.summary_period_s, 5.0);
  EXPECT_EQ(c.max_path_vertices, 4096u);
  EXPECT_EQ(c.max_segment_samples, 5000u);
  EXPECT_TRUE(c.altitudes_m.empty());
  EXPECT_EQ(c.max_uavs_per_participant, 0);
  EXPECT_EQ(c.max_live_path_vertices, 10'000'000u);
  EXPECT_GE(effective_worker_threads(c), 1);
}

std::string file_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The standby's example (deploy/config/roles) follows the same shard as its primary's.
TEST(ServiceConfig, StandbyExampleIsTheShardsStandby) {
  const std::string roles = std::string(SKYLINK_SOURCE_DIR) + "/deploy/config/roles/";
  const ServiceConfigLoad primary = parse_service_config_text(
      file_text(roles + "shard-a.yaml"));  // parsed only: the security files are not here
  const ServiceConfigLoad standby =
      parse_service_config_text(file_text(roles + "shard-a-standby.yaml"));
  ASSERT_TRUE(primary.errors.empty()) << format_errors(primary.errors);
  ASSERT_TRUE(standby.errors.empty()) << format_errors(standby.errors);
  EXPECT_EQ(primary.config.role, ServiceRole::primary);
  EXPECT_EQ(standby.config.role, ServiceRole::standby);
  EXPECT_EQ(standby.config.domain_id, primary.config.domain_id);
  EXPECT_EQ(standby.config.partition, primary.config.partition);
  EXPECT_EQ(standby.config.shard_uav_ids, primary.config.shard_uav_ids);
  EXPECT_EQ(standby.config.udp_only, primary.config.udp_only);
}

TEST(ServiceConfig, ExampleFileHoldsTheDefaults) {
  const ServiceConfigLoad load =
      load_service_config_file(std::string(SKYLINK_SOURCE_DIR) + "/deploy/config/netsvc.yaml");
  ASSERT_TRUE(load.errors.empty()) << format_errors(load.errors);
  const ServiceConfig d;
  const ServiceConfig& c = load.config;
  EXPECT_EQ(c.domain_id, d.domain_id);
  EXPECT_EQ(c.qos_file, d.qos_file);
  EXPECT_EQ(c.partition, d.partition);
  EXPECT_EQ(c.clock, d.clock);
  EXPECT_EQ(c.role, d.role);
  EXPECT_EQ(c.resume, d.resume);
  EXPECT_EQ(c.time_scale, d.time_scale);
  EXPECT_EQ(c.command_deadline_s, d.command_deadline_s);
  EXPECT_EQ(c.done_linger_s, d.done_linger_s);
  EXPECT_EQ(c.worker_threads, d.worker_threads);
  EXPECT_EQ(c.max_uavs, d.max_uavs);
  EXPECT_EQ(c.summary_period_s, d.summary_period_s);
  EXPECT_EQ(c.metrics_listen, d.metrics_listen);
  EXPECT_EQ(c.max_path_vertices, d.max_path_vertices);
  EXPECT_EQ(c.max_segment_samples, d.max_segment_samples);
  EXPECT_EQ(c.altitudes_m, d.altitudes_m);
  EXPECT_EQ(c.max_uavs_per_participant, d.max_uavs_per_participant);
  EXPECT_EQ(c.max_live_path_vertices, d.max_live_path_vertices);
  EXPECT_EQ(c.uav_id_owners, d.uav_id_owners);
  // The one key not at its default: the deployment files turn DDS Security on, with the
  // files of identity netsvc in /etc/skylink/security.
  EXPECT_FALSE(d.security.enabled);
  EXPECT_TRUE(c.security.enabled);
  const dds::SecurityFiles expected = dds::security_files_in("/etc/skylink/security", "netsvc");
  EXPECT_EQ(c.security.files.identity_ca, expected.identity_ca);
  EXPECT_EQ(c.security.files.certificate, expected.certificate);
  EXPECT_EQ(c.security.files.private_key, expected.private_key);
  EXPECT_EQ(c.security.files.permissions_ca, expected.permissions_ca);
  EXPECT_EQ(c.security.files.governance, expected.governance);
  EXPECT_EQ(c.security.files.permissions, expected.permissions);
  ServiceConfig unsecured = c;
  unsecured.security.enabled = false;
  EXPECT_TRUE(validate_service_config(unsecured).empty());
}

TEST(ServiceConfig, SecurityFilesAreCheckedWhenEnabled) {
  ServiceConfig c;
  c.security.enabled = true;
  c.security.files = dds::security_files_in("/nonexistent/pki", "netsvc");
  const FieldErrors errors = validate_service_config(c);
  for (const char* key : {"identity_ca", "certificate", "private_key", "permissions_ca",
                          "governance", "permissions"}) {
    EXPECT_TRUE(has_field(errors, std::string("service.security.") + key)) << key;
  }
  c.security.enabled = false;
  EXPECT_TRUE(validate_service_config(c).empty());
}

TEST(ServiceConfig, ReadsTheSecuritySection) {
  const ServiceConfigLoad load = parse_service_config_text(R"(
service:
  security:
    enabled: true
    identity_ca: a.pem
    certificate: b.pem
    private_key: c.pem
    permissions_ca: d.pem
    governance: e.p7s
    permissions: f.p7s
)");
  ASSERT_TRUE(load.errors.empty()) << format_errors(load.errors);
  const dds::SecurityConfig& s = load.config.security;
  EXPECT_TRUE(s.enabled);
  EXPECT_EQ(s.files.identity_ca, "a.pem");
  EXPECT_EQ(s.files.certificate, "b.pem");
  EXPECT_EQ(s.files.private_key, "c.pem");
  EXPECT_EQ(s.files.permissions_ca, "d.pem");
  EXPECT_EQ(s.files.governance, "e.p7s");
  EXPECT_EQ(s.files.permissions, "f.p7s");
  const ServiceConfigLoad bad = parse_service_config_text(R"(
service:
  security:
    enabled: maybe
    certificat: b.pem
)");
  EXPECT_TRUE(has_field(bad.errors, "service.security.enabled"));
  EXPECT_TRUE(has_field(bad.errors, "service.security.certificat"));
}

TEST(ServiceConfig, ReadsEveryKey) {
  const ServiceConfigLoad load = parse_service_config_text(R"(
service:
  domain_id: 17
  qos_file: ""
  partition: fleet_a
  shard_uav_ids: "1-5000,7000"
  udp_only: true
  clock: realtime
  role: standby
  resume: true
  time_scale: 0.25
  command_deadline_s: 2.5
  done_linger_s: 0
  worker_threads: 3
  max_uavs: 500
  summary_period_s: 1.5
  max_path_vertices: 20000
  max_segment_samples: 800
  altitudes_m: [150, 120.5]
  max_uavs_per_participant: 50
  max_live_path_vertices: 123456
  uav_id_owners:
    fleet-a: "1-5000"
    fleet-b: "5001-6000,7000"
)");
  ASSERT_TRUE(load.errors.empty()) << format_errors(load.errors);
  const ServiceConfig& c = load.config;
  EXPECT_EQ(c.domain_id, 17u);
  EXPECT_EQ(c.partition, "fleet_a");
  EXPECT_EQ(c.shard_uav_ids, "1-5000,7000");
  EXPECT_TRUE(c.udp_only);
  EXPECT_EQ(c.clock, ClockMode::realtime);
  EXPECT_EQ(c.role, ServiceRole::standby);
  EXPECT_TRUE(c.resume);
  EXPECT_EQ(c.time_scale, 0.25);
  EXPECT_EQ(c.command_deadline_s, 2.5);
  EXPECT_EQ(c.done_linger_s, 0.0);
  EXPECT_EQ(c.worker_threads, 3);
  EXPECT_EQ(c.max_uavs, 500);
  EXPECT_EQ(c.summary_period_s, 1.5);
  EXPECT_EQ(c.max_path_vertices, 20'000u);
  EXPECT_EQ(c.max_segment_samples, 800u);
  EXPECT_EQ(c.altitudes_m, (std::vector<double>{150.0, 120.5}));
  EXPECT_EQ(c.max_uavs_per_participant, 50);
  EXPECT_EQ(c.max_live_path_vertices, 123'456u);
  EXPECT_EQ(c.uav_id_owners,
            (std::vector<UavIdAllocation>{{"fleet-a", "1-5000"}, {"fleet-b", "5001-6000,7000"}}));
  EXPECT_EQ(effective_worker_threads(c), 3);
}

// A resuming service talks UDPv4 only, so that one restarted after a crash never takes over
// the dead process's shared-memory port.
TEST(ServiceConfig, ResumeTalksUdpOnly) {
  ServiceConfig c;
  EXPECT_FALSE(effective_udp_only(c));
  c.resume = true;
  EXPECT_TRUE(effective_udp_only(c));
  c.resume = false;
  c.udp_only = true;
  EXPECT_TRUE(effective_udp_only(c));
}

TEST(ServiceConfig, UnknownKeysAreErrors) {
  const ServiceConfigLoad load = parse_service_config_text(R"(
service:
  workers: 3
network:
  isd_m: 500
)");
  const FieldError* inner = find_field(load.errors, "service.workers");
  ASSERT_NE(inner, nullptr) << format_errors(load.errors);
  EXPECT_NE(inner->allowed.find("worker_threads"), std::string::npos);  // names the real keys
  EXPECT_TRUE(has_field(load.errors, "network"));
}

TEST(ServiceConfig, WrongTypesNameTheField) {
  const ServiceConfigLoad load = parse_service_config_text(R"(
service:
  domain_id: -1
  clock: fast
  role: backup
  time_scale: quick
  max_uavs: 2.5
  worker_threads: [1, 2]
)");
  EXPECT_TRUE(has_field(load.errors, "service.domain_id"));
  EXPECT_TRUE(has_field(load.errors, "service.clock"));
  EXPECT_TRUE(has_field(load.errors, "service.time_scale"));
  EXPECT_TRUE(has_field(load.errors, "service.max_uavs"));
  EXPECT_TRUE(has_field(load.errors, "service.worker_threads"));
  const FieldError* clock = find_field(load.errors, "service.clock");
  ASSERT_NE(clock, nullptr);
  EXPECT_EQ(clock->value, "fast");
  EXPECT_EQ(clock->allowed, "lockstep or realtime");
  const FieldError* role = find_field(load.errors, "service.role");
  ASSERT_NE(role, nullptr);
  EXPECT_EQ(role->value, "backup");
  EXPECT_EQ(role->allowed, "primary or standby");
}

TEST(ServiceConfig, RangesAreCheckedWithValueAndAllowedRange) {
  ServiceConfig c;
  c.domain_id = 233;
  c.qos_file = "no/such/profiles.xml";
  c.time_scale = 0.0;
  c.command_deadline_s = std::numeric_limits<double>::quiet_NaN();
  c.done_linger_s = -1.0;
  c.worker_threads = 2000;
  c.max_uavs = 0;
  c.summary_period_s = std::numeric_limits<double>::infinity();
  c.shard_uav_ids = "1-50,40-";
  const FieldErrors errors = validate_service_config(c);
  EXPECT_EQ(errors.size(), 9u) << format_errors(errors);
  const FieldError* shard = find_field(errors, "service.shard_uav_ids");
  ASSERT_NE(shard, nullptr);
  EXPECT_EQ(shard->value, "1-50,40-");
  EXPECT_NE(shard->allowed.find("first-last"), std::string::npos);
  const FieldError* domain = find_field(errors, "service.domain_id");
  ASSERT_NE(domain, nullptr);
  EXPECT_EQ(domain->value, "233");
  EXPECT_NE(domain->allowed.find("[0, 232]"), std::string::npos);
  const FieldError* scale = find_field(errors, "service.time_scale");
  ASSERT_NE(scale, nullptr);
  EXPECT_EQ(scale->value, "0");
  EXPECT_EQ(scale->allowed, "(0, 1000000]");
  for (const char* field :
       {"service.qos_file", "service.command_deadline_s", "service.done_linger_s",
        "service.worker_threads", "service.max_uavs", "service.summary_period_s"}) {
    EXPECT_TRUE(has_field(errors, field)) << field;
  }
}

TEST(ServiceConfig, MetricsListenIsAnAddressAndAPort) {
  for (const char* good : {"127.0.0.1:9464", "0.0.0.0:0", "[::1]:65535", "localhost:80"}) {
    ServiceConfig c;
    c.metrics_listen = good;
    EXPECT_TRUE(validate_service_config(c).empty()) << good;
  }
  for (const char* bad :
       {"9464", ":9464", "127.0.0.1:", "127.0.0.1:65536", "host:port", "127.0.0.1:123456"}) {
    ServiceConfig c;
    c.metrics_listen = bad;
    const FieldErrors errors = validate_service_config(c);
    const FieldError* e = find_field(errors, "service.metrics_listen");
    ASSERT_NE(e, nullptr) << bad;
    EXPECT_EQ(e->value, bad);
    EXPECT_NE(e->allowed.find("ADDRESS:PORT with a port of 0..65535"), std::string::npos);
  }
}

TEST(ServiceConfig, EffectiveYamlReadsBackTheSame) {
  ServiceConfig c;
  c.domain_id = 42;
  c.partition = "p q";
  c.shard_uav_ids = "10-20";
  c.udp_only = true;
  c.clock = ClockMode::realtime;
  c.time_scale = 0.1;  // not exact in binary: the YAML must keep every digit
  c.command_deadline_s = 1.0 / 3.0;
  c.done_linger_s = 0.0;
  c.worker_threads = 7;
  c.max_uavs = 123;
  c.summary_period_s = 0.0;
  c.metrics_listen = "127.0.0.1:9464";
  c.max_path_vertices = 777;
  c.max_segment_samples = 1;
  c.altitudes_m = {150.0, 100.0 / 3.0};
  c.max_uavs_per_participant = 12;
  c.max_live_path_vertices = 4321;
  c.uav_id_owners = {{"fleet a", "1-5"}, {"b", "6"}};
  const ServiceConfigLoad load = parse_service_config_text(service_config_to_yaml(c));
  ASSERT_TRUE(load.errors.empty()) << format_errors(load.errors);
  EXPECT_EQ(load.config.domain_id, c.domain_id);
  EXPECT_EQ(load.config.partition, c.partition);
  EXPECT_EQ(load.config.shard_uav_ids, c.shard_uav_ids);
  EXPECT_EQ(load.config.udp_only, c.udp_only);
  EXPECT_EQ(load.config.clock, c.clock);
  EXPECT_EQ(load.config.time_scale, c.time_scale);
  EXPECT_EQ(load.config.command_deadline_s, c.command_deadline_s);
  EXPECT_EQ(load.config.worker_threads, c.worker_threads);
  EXPECT_EQ(load.config.max_uavs, c.max_uavs);
  EXPECT_EQ(load.config.metrics_listen, c.metrics_listen);
  EXPECT_EQ(load.config.max_path_vertices, c.max_path_vertices);
  EXPECT_EQ(load.config.max_segment_samples, c.max_segment_samples);
  EXPECT_EQ(load.config.altitudes_m, c.altitudes_m);
  EXPECT_EQ(load.config.max_uavs_per_participant, c.max_uavs_per_participant);
  EXPECT_EQ(load.config.max_live_path_vertices, c.max_live_path_vertices);
  EXPECT_EQ(load.config.uav_id_owners, c.uav_id_owners);
  // No altitudes: an empty list, read back as none.
  c.altitudes_m.clear();
  const ServiceConfigLoad empty = parse_service_config_text(service_config_to_yaml(c));
  ASSERT_TRUE(empty.errors.empty()) << format_errors(empty.errors);
  EXPECT_TRUE(empty.config.altitudes_m.empty());
}

TEST(ServiceConfig, RegistrationBoundsAreCheckedWithValueAndAllowedRange) {
  const auto errors_of = [](const ServiceConfig& c) { return validate_service_config(c); };
  ServiceConfig c;
  c.max_path_vertices = 16;
  c.max_segment_samples = 1;
  c.altitudes_m = {22.6, 300.0};
  EXPECT_TRUE(errors_of(c).empty()) << format_errors(errors_of(c));
  c.max_path_vertices = 1'000'000;
  c.max_segment_samples = 1'000'000;
  EXPECT_TRUE(errors_of(c).empty()) << format_errors(errors_of(c));

  for (const std::uint32_t bad : {15u, 1'000'001u}) {
    ServiceConfig v;
    v.max_path_vertices = bad;
    const FieldErrors errors = errors_of(v);
    ASSERT_EQ(errors.size(), 1u) << format_errors(errors);
    EXPECT_EQ(errors[0].field, "service.max_path_vertices");
    EXPECT_EQ(errors[0].value, std::to_string(bad));
    EXPECT_EQ(errors[0].allowed, "[16, 1000000]");
  }
  for (const std::uint32_t bad : {0u, 1'000'001u}) {
    ServiceConfig v;
    v.max_segment_samples = bad;
    const FieldErrors errors = errors_of(v);
    ASSERT_EQ(errors.size(), 1u) << format_errors(errors);
    EXPECT_EQ(errors[0].field, "service.max_segment_samples");
    EXPECT_EQ(errors[0].value, std::to_string(bad));
    EXPECT_EQ(errors[0].allowed, "[1, 1000000]");
  }

  ServiceConfig v;
  v.altitudes_m = {150.0, 22.5, 300.5, std::numeric_limits<double>::quiet_NaN(), 150.0};
  const FieldErrors errors = errors_of(v);
  ASSERT_EQ(errors.size(), 4u) << format_errors(errors);
  EXPECT_EQ(errors[0].to_string(),
            "service.altitudes_m[1]: got 22.5, allowed (22.5, 300] (TR 36.777 UMa-AV)");
  EXPECT_EQ(errors[1].field, "service.altitudes_m[2]");
  EXPECT_EQ(errors[2].field, "service.altitudes_m[3]");
  EXPECT_EQ(errors[3].to_string(),
            "service.altitudes_m[4]: got 150, allowed an altitude not listed before");
  v.altitudes_m.clear();
  for (int i = 0; i < 17; ++i) v.altitudes_m.push_back(100.0 + i);
  const FieldErrors too_many = errors_of(v);
  const FieldError* many = find_field(too_many, "service.altitudes_m");
  ASSERT_NE(many, nullptr);
  EXPECT_EQ(many->value, "17 altitudes");
  EXPECT_EQ(many->allowed, "at most 16 (one radio map each)");
  v.altitudes_m.pop_back();
  EXPECT_TRUE(errors_of(v).empty());
}

TEST(ServiceConfig, FleetBoundsAreCheckedWithValueAndAllowedRange) {
  ServiceConfig c;
  c.max_uavs = 100;
  c.max_uavs_per_participant = 101;
  c.max_live_path_vertices = 1'000'000'001;
  const FieldErrors errors = validate_service_config(c);
  ASSERT_EQ(errors.size(), 2u) << format_errors(errors);
  EXPECT_EQ(errors[0].field, "service.max_uavs_per_participant");
  EXPECT_EQ(errors[0].value, "101");
  EXPECT_EQ(errors[0].allowed, "[0, max_uavs = 100] (0 = max_uavs)");
  EXPECT_EQ(errors[1].field, "service.max_live_path_vertices");
  EXPECT_EQ(errors[1].allowed, "[0, 1000000000] (0 = no bound)");
  c.max_uavs_per_participant = 100;
  c.max_live_path_vertices = 0;
  EXPECT_TRUE(validate_service_config(c).empty());
}

TEST(ServiceConfig, UavIdOwnersInYamlNameTheEntry) {
  ServiceConfigLoad load = parse_service_config_text(R"(
service:
  uav_id_owners: [fleet-a]
)");
  EXPECT_TRUE(has_field(load.errors, "service.uav_id_owners"));
  load = parse_service_config_text(R"(
service:
  uav_id_owners:
    fleet-a: [1, 2]
)");
  EXPECT_TRUE(has_field(load.errors, "service.uav_id_owners.fleet-a"));
  load = parse_service_config_text(R"(
service:
  uav_id_owners:
    fleet-a: "1-10"
    fleet-b: "10"
)");
  ASSERT_TRUE(load.errors.empty()) << format_errors(load.errors);
  const FieldErrors errors = validate_service_config(load.config);
  ASSERT_EQ(errors.size(), 1u) << format_errors(errors);
  EXPECT_EQ(errors[0].field, "service.uav_id_owners.fleet-b");
}

TEST(ServiceConfig, RegistrationBoundsInYaml) {
  const ServiceConfigLoad load = parse_service_config_text(R"(
service:
  max_path_vertices: 15
  max_segment_samples: many
  altitudes_m: [150, high]
)");
  const FieldError* vertices = find_field(load.errors, "service.max_path_vertices");
  ASSERT_NE(vertices, nullptr) << format_errors(load.errors);
  EXPECT_EQ(vertices->allowed, "an integer in [16, 1000000]");
  EXPECT_TRUE(has_field(load.errors, "service.max_segment_samples"));
  const FieldError* altitude = find_field(load.errors, "service.altitudes_m[1]");
  ASSERT_NE(altitude, nullptr) << format_errors(load.errors);
  EXPECT_EQ(altitude->value, "high");
  EXPECT_EQ(altitude->allowed, "a number");
  const ServiceConfigLoad scalar = parse_service_config_text("service:\n  altitudes_m: 150\n");
  const FieldError* list = find_field(scalar.errors, "service.altitudes_m");
  ASSERT_NE(list, nullptr) << format_errors(scalar.errors);
  EXPECT_EQ(list->allowed, "a list of numbers, e.g. [150, 120]");
  const ServiceConfigLoad none = parse_service_config_text("service:\n  altitudes_m:\n");
  EXPECT_TRUE(none.errors.empty()) << format_errors(none.errors);
  EXPECT_TRUE(none.config.altitudes_m.empty());
}

CommandLine parse(std::vector<std::string> args) {
  CLI::App app;
  CommandLine command_line;
  add_command_line(app, command_line);
  args.insert(args.begin(), "skylink-netsvc");
  std::vector<char*> argv;
  for (std::string& arg : args) argv.push_back(arg.data());
  app.parse(static_cast<int>(argv.size()), argv.data());
  return command_line;
}

TEST(CommandLine, FlagsOverrideTheServiceFile) {
  // The example file with security off: its certificates are not on this machine.
  std::ifstream in(std::string(SKYLINK_SOURCE_DIR) + "/deploy/config/netsvc.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const auto at = yaml.find("    enabled: true");
  ASSERT_NE(at, std::string::npos);
  yaml.replace(at, 17, "    enabled: false");
  const std::string file = ::testing::TempDir() + "netsvc_unsecured.yaml";
  std::ofstream(file) << yaml;
  const NetsvcConfig config = resolve_config(
      parse({"--service-config", file, "--domain", "9", "--clock", "realtime", "--time-scale",
             "0.5", "--max-uavs", "100", "--workers", "1", "--standby", "--resume"}));
  EXPECT_EQ(config.service.domain_id, 9u);
  EXPECT_EQ(config.service.role, ServiceRole::standby);
  EXPECT_TRUE(config.service.resume);
  EXPECT_EQ(config.service.clock, ClockMode::realtime);
  EXPECT_EQ(config.service.time_scale, 0.5);
  EXPECT_EQ(config.service.max_uavs, 100);
  EXPECT_EQ(config.service.worker_threads, 1);
  EXPECT_EQ(config.service.command_deadline_s, 10.0);  // from the file
  // No --config: the embedded paper scenario (paper Table I: ISD 1000 m, 150 m altitude).
  EXPECT_EQ(config.scenario.network.isd_m, 1000.0);
  EXPECT_EQ(config.scenario.uav.altitude_m, 150.0);
}

TEST(CommandLine, BadValuesAreReportedTogether) {
  try {
    resolve_config(parse({"--clock", "sometimes", "--command-deadline", "-3", "--max-uavs", "0"}));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(has_field(e.errors(), "--clock"));
    EXPECT_TRUE(has_field(e.errors(), "service.command_deadline_s"));
    EXPECT_TRUE(has_field(e.errors(), "service.max_uavs"));
  }
}

TEST(CommandLine, MissingFilesAreErrors) {
  try {
    resolve_config(parse({"--config", "no/such/scenario.yaml", "--service-config", "nope.yaml"}));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(has_field(e.errors(), "--service-config"));
    EXPECT_GE(e.errors().size(), 2u) << e.what();
  }
}

}  // namespace
}  // namespace skylink::netsvc
