#include "skylink/netsvc/registration_check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "skylink/config/validate_scenario.hpp"
#include "skylink/status.h"

namespace skylink::netsvc {

namespace {

std::string name(const char* field) {
  return std::string("registration.") + field;
}

std::string text(double value) {
  return fmt::format("{}", value);
}

// Adds an error unless value is finite and ok(value). Returns whether it passed.
template <class Predicate>
bool require(FieldErrors& errors, const char* field, double value, Predicate ok,
             const std::string& allowed) {
  if (std::isfinite(value) && ok(value)) return true;
  errors.push_back({name(field), text(value), allowed});
  return false;
}

bool require_positive(FieldErrors& errors, const char* field, double value) {
  return require(
      errors, field, value, [](double v) { return v > 0.0; }, "(0, inf), finite");
}

// Works for core's Point2 and for the IDL's Waypoint (accessors).
double x_of(const Point2& p) {
  return p.x_m;
}
double y_of(const Point2& p) {
  return p.y_m;
}
double x_of(const msg::Waypoint& w) {
  return w.x_m();
}
double y_of(const msg::Waypoint& w) {
  return w.y_m();
}

template <class Points>
double polyline_length_m(const Points& points) {
  double length_m = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    length_m +=
        std::hypot(x_of(points[i]) - x_of(points[i - 1]), y_of(points[i]) - y_of(points[i - 1]));
  }
  return length_m;
}

// ceil(count) as an integer; NaN, negative counts and counts past the range saturate.
std::uint64_t saturated_count(double count) {
  constexpr double kTop = 18'446'744'073'709'549'568.0;  // the largest double below 2^64
  if (!(count >= 0.0 && count <= kTop)) return std::numeric_limits<std::uint64_t>::max();
  return static_cast<std::uint64_t>(std::ceil(count));
}

// The RD path's vertex bound (registration_path_vertices): 4 + L (3 / leg + 1 / W + 1 / H).
double per_metre_vertices(double leg_m, const std::array<double, 2>& area_m) {
  return 3.0 / leg_m + 1.0 / area_m[0] + 1.0 / area_m[1];
}
constexpr double kFixedVertices = 4.0;

// Segment length / spacing; its ceiling is the most samples one segment holds (the multiples
// of the spacing in a half-open interval of the segment's length).
double segment_samples(double path_length_m, std::uint32_t segments, double spacing_m) {
  return path_length_m / static_cast<double>(segments) / spacing_m;
}

std::string listed(const std::vector<double>& values) {
  std::string out;
  for (const double v : values) out += (out.empty() ? "" : ", ") + fmt::format("{}", v);
  return "[" + out + "]";
}

void check_uav(const msg::Registration& s, const RegistrationLimits& limits, FieldErrors& errors) {
  const bool altitude_ok = require(
      errors, "altitude_m", s.altitude_m(),
      [](double h) { return h > kMinAltitude_m && h <= kMaxAltitude_m; },
      fmt::format("({}, {}] (TR 36.777 UMa-AV)", kMinAltitude_m, kMaxAltitude_m));
  // A new altitude would need a radio map of its own: built on a worker, held for good.
  const std::vector<double>& served = limits.altitudes_m;
  if (altitude_ok && !served.empty() &&
      std::find(served.begin(), served.end(), s.altitude_m()) == served.end()) {
    errors.push_back({name("altitude_m"), text(s.altitude_m()),
                      fmt::format("one of {} (service.altitudes_m, the altitudes with a radio map)",
                                  listed(served))});
  }
  const bool v_min_ok = require_positive(errors, "v_min_mps", s.v_min_mps());
  const bool v_max_ok = v_min_ok ? require(
                                       errors, "v_max_mps", s.v_max_mps(),
                                       [&](double v) { return v >= s.v_min_mps(); },
                                       fmt::format("[v_min_mps = {}, inf), finite", s.v_min_mps()))
                                 : require_positive(errors, "v_max_mps", s.v_max_mps());
  if (require_positive(errors, "v_step_mps", s.v_step_mps()) && v_min_ok && v_max_ok) {
    const double speeds = std::floor((s.v_max_mps() - s.v_min_mps()) / s.v_step_mps()) + 1.0;
    if (speeds > kMaxSpeeds) {
      errors.push_back(
          {name("v_step_mps"), text(s.v_step_mps()),
           fmt::format(">= {} (at most {} speeds)",
                       (s.v_max_mps() - s.v_min_mps()) / (kMaxSpeeds - 1.0), kMaxSpeeds)});
    }
  }
  require_positive(errors, "a_max_mps2", s.a_max_mps2());
}

// Returns the length of the path that will be flown, or NaN when it is not known.
double check_path(const msg::Registration& s, const dds::UavRegistration& r,
                  const std::array<double, 2>& area_m, const RegistrationLimits& limits,
                  FieldErrors& errors) {
  const auto max_vertices = static_cast<double>(limits.max_path_vertices);
  if (r.waypoints.empty()) {
    const bool path_ok = require_positive(errors, "path_length_m", s.path_length_m());
    const bool leg_ok = require_positive(errors, "leg_length_m", s.leg_length_m());
    if (!(path_ok && leg_ok)) return std::nan("");
    // The trajectory is built at registration and held for the whole flight.
    const double max_path_m = std::max(
        0.0, (max_vertices - kFixedVertices) / per_metre_vertices(s.leg_length_m(), area_m));
    if (s.path_length_m() > max_path_m) {
      errors.push_back({name("path_length_m"), text(s.path_length_m()),
                        fmt::format("(0, {}] for leg_length_m {} in a {} x {} m area (at most {} "
                                    "path vertices, service.max_path_vertices)",
                                    max_path_m, s.leg_length_m(), area_m[0], area_m[1],
                                    limits.max_path_vertices)});
      return std::nan("");
    }
    return s.path_length_m();
  }
  if (r.waypoints.size() < 2) {
    errors.push_back({name("waypoints"), fmt::format("{} point", r.waypoints.size()),
                      fmt::format("2 to {} points, or none for the RD path", msg::MAX_WAYPOINTS)});
    return std::nan("");
  }
  if (r.waypoints.size() > limits.max_path_vertices) {
    errors.push_back(
        {name("waypoints"), fmt::format("{} points", r.waypoints.size()),
         fmt::format("2 to {} points (service.max_path_vertices)", limits.max_path_vertices)});
    return std::nan("");
  }
  for (std::size_t i = 0; i < r.waypoints.size(); ++i) {
    const Point2& p = r.waypoints[i];
    if (!std::isfinite(p.x_m) || !std::isfinite(p.y_m)) {
      errors.push_back({fmt::format("registration.waypoints[{}]", i),
                        fmt::format("({}, {})", p.x_m, p.y_m), "finite x_m and y_m"});
      return std::nan("");
    }
  }
  const double length_m = polyline_length_m(r.waypoints);
  if (!(std::isfinite(length_m) && length_m > 0.0)) {
    errors.push_back({name("waypoints"), fmt::format("path length {} m", length_m),
                      "a path longer than 0 m, finite"});
    return std::nan("");
  }
  return length_m;
}

void check_sampling(const msg::Registration& s, double path_length_m,
                    const RegistrationLimits& limits, FieldErrors& errors) {
  const bool segments_ok = s.segments() >= 1 && s.segments() <= kMaxSegments;
  if (!segments_ok) {
    errors.push_back(
        {name("segments"), std::to_string(s.segments()), fmt::format("[1, {}]", kMaxSegments)});
  }
  if (!(segments_ok && std::isfinite(path_length_m))) {
    require_positive(errors, "sample_spacing_m", s.sample_spacing_m());
    return;
  }
  // Every segment must hold at least one link sample.
  const double segment_m = path_length_m / s.segments();
  if (!require(
          errors, "sample_spacing_m", s.sample_spacing_m(),
          [&](double d) { return d > 0.0 && d <= segment_m; },
          fmt::format("(0, {}] (path / segments)", segment_m))) {
    return;
  }
  // A segment is computed at once on one worker: its samples bound one command's compute.
  const double min_spacing_m = segment_m / static_cast<double>(limits.max_segment_samples);
  if (s.sample_spacing_m() < min_spacing_m) {
    errors.push_back({name("sample_spacing_m"), text(s.sample_spacing_m()),
                      fmt::format("[{}, {}] (at most {} link samples per segment, "
                                  "service.max_segment_samples)",
                                  min_spacing_m, segment_m, limits.max_segment_samples)});
  } else if (path_length_m / s.sample_spacing_m() > kMaxPathSamples) {
    errors.push_back({name("sample_spacing_m"), text(s.sample_spacing_m()),
                      fmt::format(">= {} (at most {} samples)", path_length_m / kMaxPathSamples,
                                  kMaxPathSamples)});
  }
}

void check_link(const msg::Registration& s, int prb_total, FieldErrors& errors) {
  if (s.prb_uav() < 1 || s.prb_uav() > prb_total) {
    errors.push_back({name("prb_uav"), std::to_string(s.prb_uav()),
                      fmt::format("[1, {}] (network.prb_total)", prb_total)});
  }
  require_positive(errors, "target_rate_bps", s.target_rate_bps());
}

}  // namespace

RegistrationLimits registration_limits(const NetsvcConfig& config) {
  RegistrationLimits limits;
  limits.max_path_vertices = config.service.max_path_vertices;
  limits.max_segment_samples = config.service.max_segment_samples;
  limits.altitudes_m = radio_map_altitudes_m(config);
  return limits;
}

RegistrationCheck check_registration(const msg::Registration& sample, const Scenario& base,
                                     const RegistrationLimits& limits) {
  RegistrationCheck check;
  dds::RegistrationTranslation translation = dds::to_core(sample, base.uav);
  check.registration = std::move(translation.registration);
  FieldErrors& errors = check.errors;
  // The boundary rule only matters for the RD path; with waypoints it is ignored.
  for (FieldError& e : translation.errors) {
    if (e.field == "registration.boundary" && !sample.waypoints().empty()) continue;
    if (e.field == "registration.segments") continue;  // check_sampling reports it
    errors.push_back(std::move(e));
  }
  const bool waypoints_representable = sample.waypoints().size() <= msg::MAX_WAYPOINTS;
  if (sample.uav_id() == msg::WRITER_HEARD_UAV_ID) {
    errors.push_back({name("uav_id"), std::to_string(sample.uav_id()),
                      fmt::format("[0, {}] ({} is the service's hello, status.idl)",
                                  msg::WRITER_HEARD_UAV_ID - 1, msg::WRITER_HEARD_UAV_ID)});
  }
  check_uav(sample, limits, errors);
  double path_length_m = std::nan("");
  if (waypoints_representable) {
    path_length_m = check_path(sample, check.registration, base.network.area_m, limits, errors);
  }
  check_sampling(sample, path_length_m, limits, errors);
  check_link(sample, base.network.prb_total, errors);
  check.path_length_m = path_length_m;
  return check;
}

std::uint64_t registration_cost_samples(const msg::Registration& sample) {
  const double path_length_m =
      sample.waypoints().empty() ? sample.path_length_m() : polyline_length_m(sample.waypoints());
  return saturated_count(
      segment_samples(path_length_m, sample.segments(), sample.sample_spacing_m()));
}

std::uint64_t registration_path_vertices(const msg::Registration& sample,
                                         const std::array<double, 2>& area_m) {
  if (!sample.waypoints().empty()) return sample.waypoints().size();
  return saturated_count(kFixedVertices + sample.path_length_m() *
                                              per_metre_vertices(sample.leg_length_m(), area_m));
}

MissionPlan make_registration_plan(const MissionWorld& world,
                                   const dds::UavRegistration& registration) {
  Scenario scenario = world.scenario();
  const UavConfig& uav = registration.uav;
  scenario.uav.altitude_m = uav.altitude_m;
  scenario.uav.v_min_mps = uav.v_min_mps;
  scenario.uav.v_max_mps = uav.v_max_mps;
  scenario.uav.v_step_mps = uav.v_step_mps;
  scenario.uav.a_max_mps2 = uav.a_max_mps2;
  scenario.mission = registration.mission;
  const std::uint64_t seed = registration.mission.seed;
  if (registration.waypoints.empty()) return make_mission_plan(scenario, seed);
  return make_mission_plan(scenario, Trajectory(registration.waypoints), seed);
}

MissionIdentity mission_identity(const msg::Registration& s) {
  MissionIdentity id;
  id.altitude_m = s.altitude_m();
  id.v_min_mps = s.v_min_mps();
  id.v_max_mps = s.v_max_mps();
  id.v_step_mps = s.v_step_mps();
  id.a_max_mps2 = s.a_max_mps2();
  id.explicit_path = !s.waypoints().empty();
  if (!id.explicit_path) {
    id.rd_seed = s.rd_seed();
    id.path_length_m = s.path_length_m();
    id.leg_length_m = s.leg_length_m();
    id.boundary = s.boundary();
  }
  id.segments = s.segments();
  id.prb_uav = s.prb_uav();
  id.sample_spacing_m = s.sample_spacing_m();
  id.target_rate_bps = s.target_rate_bps();
  return id;
}

bool same_mission(const msg::Registration& sample, const MissionIdentity& identity,
                  const Trajectory& trajectory) {
  if (!(mission_identity(sample) == identity)) return false;
  if (!identity.explicit_path) return true;
  const auto& points = sample.waypoints();
  const auto& vertices = trajectory.vertices();
  return points.size() == vertices.size() &&
         std::equal(points.begin(), points.end(), vertices.begin(),
                    [](const msg::Waypoint& w, const Point2& p) {
                      return w.x_m() == p.x_m && w.y_m() == p.y_m;
                    });
}

}  // namespace skylink::netsvc
