#include "skylink/stress/stress_options.hpp"

#include <fmt/format.h>

#include <cmath>

namespace skylink::stress {
namespace {

void check(FieldErrors& errors, bool ok, const std::string& field, const std::string& value,
           const std::string& allowed) {
  if (!ok) errors.push_back({field, value, allowed});
}

std::string text(double v) {
  return fmt::format("{}", v);
}

}  // namespace

FieldErrors validate_stress_options(const StressOptions& o) {
  FieldErrors e;
  check(e, o.uavs >= 1 && o.uavs <= kMaxUavs, "--uavs", std::to_string(o.uavs),
        fmt::format("[1, {}]", kMaxUavs));
  check(e, o.procs >= 1 && o.procs <= kMaxProcs, "--procs", std::to_string(o.procs),
        fmt::format("[1, {}]", kMaxProcs));
  check(e, std::isfinite(o.faulty_pct) && o.faulty_pct >= 0.0 && o.faulty_pct <= 100.0,
        "--faulty-pct", text(o.faulty_pct), "[0, 100] %");
  check(e, o.clock == "lockstep" || o.clock == "realtime", "--clock", o.clock,
        "lockstep or realtime");
  check(e, o.delivery == "per-uav" || o.delivery == "batch", "--delivery", o.delivery,
        "per-uav or batch");
  check(e, std::isfinite(o.time_scale) && o.time_scale > 0.0 && o.time_scale <= 1e6, "--time-scale",
        text(o.time_scale), "(0, 1e6]");
  check(e, std::isfinite(o.ramp_s) && o.ramp_s >= 0.0 && o.ramp_s <= 3600.0, "--ramp-s",
        text(o.ramp_s), "[0, 3600] s");
  check(e, std::isfinite(o.duration_s) && o.duration_s > 0.0 && o.duration_s <= 86'400.0,
        "--duration-s", text(o.duration_s), "(0, 86400] s");
  check(e, o.max_segments >= 1 && o.max_segments <= kMaxSegments, "--max-segments",
        std::to_string(o.max_segments), fmt::format("[1, {}]", kMaxSegments));
  check(e,
        std::isfinite(o.command_deadline_s) && o.command_deadline_s > 0.0 &&
            o.command_deadline_s <= 3600.0,
        "--command-deadline", text(o.command_deadline_s), "(0, 3600] s");
  check(e, o.domain <= 232, "--domain", std::to_string(o.domain), "[0, 232] (0 = from the pid)");
  check(e, o.service_workers <= 1024, "--service-workers", std::to_string(o.service_workers),
        "[0, 1024] (0 = the service's default)");
  check(e, o.first_uav_id >= 1 && std::uint64_t{o.first_uav_id} + o.uavs - 1 <= 0xFFFF'FFFFULL,
        "--first-uav-id", std::to_string(o.first_uav_id),
        "[1, 2^32 - uavs] (the ids must fit uint32)");
  check(e, o.shards >= 1 && o.shards <= kMaxShards, "--shards", std::to_string(o.shards),
        fmt::format("[1, {}]", kMaxShards));
  check(e, o.uavs < 1 || o.shards <= o.uavs, "--shards", std::to_string(o.shards),
        fmt::format("at most the {} UAVs (--uavs): every shard serves one or more", o.uavs));
  if (o.out.empty()) e.push_back({"--out", "", "an output folder"});
  const FleetSplit split = split_fleet(o);
  check(e, o.uavs < 1 || split.healthy >= o.procs, "--procs", std::to_string(o.procs),
        fmt::format("at most the {} healthy UAVs", split.healthy));
  if (!o.security_dir.empty()) {
    for (const char* identity : {kStressServiceIdentity, kStressAgentIdentity}) {
      try {
        dds::check_security_files(dds::security_files_in(o.security_dir, identity));
      } catch (const dds::SecurityError& error) {
        for (const dds::SecurityFileError& f : error.errors()) {
          e.push_back({fmt::format("--security-dir ({} {})", identity, f.field), f.path,
                       fmt::format("a scripts/make-pki.sh folder with identity {} (found: {})",
                                   identity, f.problem)});
        }
      }
    }
  }
  return e;
}

dds::SecurityConfig stress_agent_security(const StressOptions& o) {
  dds::SecurityConfig security;
  if (o.security_dir.empty()) return security;
  security.enabled = true;
  security.files = dds::security_files_in(o.security_dir, kStressAgentIdentity);
  return security;
}

FleetSplit split_fleet(const StressOptions& o) {
  FleetSplit s;
  s.faulty = static_cast<std::uint32_t>(std::llround(o.uavs * o.faulty_pct / 100.0));
  if (s.faulty > o.uavs) s.faulty = o.uavs;
  s.healthy = o.uavs - s.faulty;
  return s;
}

std::uint32_t FleetSplit::first(const StressOptions& o, int index) const {
  if (index >= static_cast<int>(o.procs)) return o.first_uav_id + healthy;
  const std::uint64_t i = static_cast<std::uint64_t>(index);
  return o.first_uav_id + static_cast<std::uint32_t>(i * healthy / o.procs);
}

std::uint32_t FleetSplit::last(const StressOptions& o, int index) const {
  if (index >= static_cast<int>(o.procs)) return o.first_uav_id + healthy + faulty - 1;
  const std::uint64_t i = static_cast<std::uint64_t>(index) + 1;
  return o.first_uav_id + static_cast<std::uint32_t>(i * healthy / o.procs) - 1;
}

UavRange shard_range(const StressOptions& o, std::uint32_t index) {
  const std::uint64_t k = o.shards;
  const auto boundary = [&](std::uint64_t i) {
    return o.first_uav_id + static_cast<std::uint32_t>(i * o.uavs / k);
  };
  return {boundary(index), boundary(std::uint64_t{index} + 1) - 1};
}

}  // namespace skylink::stress
