#include "dds_ceiling_options.hpp"

#include <fmt/format.h>

#include <cmath>

namespace skylink::ceiling {

namespace {

void check(FieldErrors& errors, bool ok, const std::string& field, const std::string& value,
           const std::string& allowed) {
  if (!ok) errors.push_back({field, value, allowed});
}

}  // namespace

FieldErrors validate_ceiling_options(const CeilingOptions& o) {
  FieldErrors e;
  check(e, o.uavs >= 1 && o.uavs <= kMaxUavs, "--uavs", std::to_string(o.uavs),
        fmt::format("[1, {}]", kMaxUavs));
  check(e, o.procs >= 1 && o.procs <= kMaxProcs, "--procs", std::to_string(o.procs),
        fmt::format("[1, {}]", kMaxProcs));
  check(e, o.uavs < 1 || o.procs <= o.uavs, "--procs", std::to_string(o.procs),
        fmt::format("at most the {} UAVs (--uavs): every agent process flies one or more", o.uavs));
  check(e, o.segments >= 1 && o.segments <= kMaxSegments, "--segments", std::to_string(o.segments),
        fmt::format("[1, {}]", kMaxSegments));
  check(e, o.domain <= 232, "--domain", std::to_string(o.domain), "[0, 232] (0 = from the pid)");
  check(e, std::isfinite(o.timeout_s) && o.timeout_s > 0.0 && o.timeout_s <= kMaxTimeout_s,
        "--timeout-s", fmt::format("{}", o.timeout_s), fmt::format("(0, {}] s", kMaxTimeout_s));
  if (o.role == Role::agent) {
    check(e, o.index >= 0 && o.index < static_cast<int>(o.procs), "--index",
          std::to_string(o.index), fmt::format("[0, {}] (--procs - 1)", o.procs - 1));
  }
  if (o.role != Role::coordinator) {
    check(e, !o.run_dir.empty(), "--run-dir", "", "the coordinator's run folder");
  }
  return e;
}

UavSpan agent_span(const CeilingOptions& o, int index) {
  const auto boundary = [&](std::uint64_t i) {
    return 1 + static_cast<std::uint32_t>(i * o.uavs / o.procs);
  };
  const auto i = static_cast<std::uint64_t>(index);
  return {boundary(i), boundary(i + 1) - 1};
}

std::vector<std::string> child_argv(const CeilingOptions& o, const std::string& self, Role role,
                                    int index) {
  std::vector<std::string> a = {self,
                                "--role",
                                role == Role::service ? "service" : "agent",
                                "--uavs",
                                std::to_string(o.uavs),
                                "--procs",
                                std::to_string(o.procs),
                                "--segments",
                                std::to_string(o.segments),
                                "--domain",
                                std::to_string(o.domain),
                                "--timeout-s",
                                fmt::format("{}", o.timeout_s),
                                "--run-dir",
                                o.run_dir,
                                "--partition",
                                o.partition};
  if (role == Role::agent) a.insert(a.end(), {"--index", std::to_string(index)});
  if (o.udp_only) a.emplace_back("--udp-only");
  if (o.service_thread) a.emplace_back("--service-thread");
  return a;
}

const char* mode_name(const CeilingOptions& o) {
  return o.service_thread ? "thread" : "listener";
}

}  // namespace skylink::ceiling
