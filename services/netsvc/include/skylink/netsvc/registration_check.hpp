// The service's checks of a Registration (docs/dds.md, "Service", rejection rules) and the
// mission it asks for. Every field is checked: NaN and infinities, altitude in (22.5, 300],
// v_min > 0, v_min <= v_max, dv > 0, a_max > 0, path > 0, segments >= 1, spacing in
// (0, path / segments], 2..MAX_WAYPOINTS waypoints when given, prb_uav in [1, prb_total],
// target rate > 0; plus resource guards that refuse a mission the service could not hold:
// fixed ones below, and the service's limits (RegistrationLimits, from the service section).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "skylink/common/field_error.hpp"
#include "skylink/config/scenario.hpp"
#include "skylink/dds/registration_translation.hpp"
#include "skylink/mission/mission_plan.hpp"
#include "skylink/mission/mission_world.hpp"
#include "skylink/netsvc/service_config.hpp"

namespace skylink::netsvc {

// Resource guards: far above any sensible mission, low enough that one registration cannot
// make the service allocate or loop without bound.
inline constexpr double kMaxSpeeds = 1e4;  // speeds in the set
inline constexpr std::uint32_t kMaxSegments = 1'000'000;
inline constexpr double kMaxPathSamples = 1e8;  // link samples along the path

// Heap bytes a trajectory holds per vertex: a Point2 (16 B) with up to as much again of
// vector growth, and its arc length (8 B). Measured 25-40 B per vertex for paths of 600 to
// 10^6 vertices (malloc statistics around make_random_direction_trajectory).
inline constexpr std::uint64_t kTrajectoryBytesPerVertex = 40;

// The service's bounds on one registration (service.max_path_vertices,
// service.max_segment_samples, service.altitudes_m; registration_limits() translates them).
struct RegistrationLimits {
  std::uint64_t max_path_vertices = kDefaultMaxPathVertices;
  std::uint64_t max_segment_samples = kDefaultMaxSegmentSamples;
  // The altitudes with a radio map; a registration at another one is refused. Empty: no
  // altitude rule (the radio map is off and the exact model serves every altitude).
  std::vector<double> altitudes_m;
};

// The limits of a configured service: the service section's bounds, and the altitudes of
// radio_map_altitudes_m(config).
RegistrationLimits registration_limits(const NetsvcConfig& config);

struct RegistrationCheck {
  dds::UavRegistration registration;  // meaningful when errors is empty
  double path_length_m = 0.0;         // what is flown: the RD length or the waypoint polyline's
  FieldErrors errors;                 // field names "registration.<field>"
  bool ok() const { return errors.empty(); }
};

// `base` gives what a Registration does not carry: the power model, prb_total and the area
// (the RD path's vertex bound depends on it). A limit that is exceeded is reported as the
// registration field to change, with the range this service allows and the limit's key.
RegistrationCheck check_registration(const msg::Registration& sample, const Scenario& base,
                                     const RegistrationLimits& limits = {});

// What one registration costs the service, for limits over the whole fleet: the figures the
// per-registration limits bound. Meaningful for a registration check_registration accepts;
// for others (NaN, zero segments or spacing) they saturate at UINT64_MAX.
//
// Link samples of one segment, ceil(segment length / sample_spacing_m): the compute of one
// command. A sample is one link evaluation: ~3 us through the 5 m radio map at 150 m, up to
// 88 us with the exact model at 22.6 m (the low-altitude LoS mixture), measured on one core
// of a busy 2-core host. Bounded by max_segment_samples.
std::uint64_t registration_cost_samples(const msg::Registration& sample);

// Vertices of the trajectory held for the whole flight: the waypoints, or for the RD path
// an upper bound, 4 + L (3 / leg + 1 / W + 1 / H) for a path of length L in a W x H area.
// A leg of length l in direction (dx, dy) crosses at most l |dx| / W + 1 vertical and
// l |dy| / H + 1 horizontal edge images (the unfolded straight line of a billiard path), so
// with reflect it adds at most l (1/W + 1/H) + 3 vertices, and there are at most L / leg + 1
// legs. With redraw every cut at an edge starts a new leg; cuts are random, and over 20
// seeds of paths up to 10^7 m they stayed below 0.76 of this bound. Bytes: times
// kTrajectoryBytesPerVertex. Bounded by max_path_vertices.
std::uint64_t registration_path_vertices(const msg::Registration& sample,
                                         const std::array<double, 2>& area_m);

// The mission plan of an accepted registration. `world` is the one built for the
// registration's prb_uav and target_rate_bps; its scenario gives the area for the RD path.
MissionPlan make_registration_plan(const MissionWorld& world,
                                   const dds::UavRegistration& registration);

// What identifies a mission: every field that is flown. For an explicit path the RD fields
// (seed, path and leg length, boundary) are ignored and kept at zero; the waypoints are
// compared with the trajectory (same_mission).
struct MissionIdentity {
  double altitude_m = 0.0;
  double v_min_mps = 0.0;
  double v_max_mps = 0.0;
  double v_step_mps = 0.0;
  double a_max_mps2 = 0.0;
  std::uint64_t rd_seed = 0;
  double path_length_m = 0.0;
  double leg_length_m = 0.0;
  std::uint32_t segments = 0;
  std::uint8_t boundary = 0;
  bool explicit_path = false;
  std::uint16_t prb_uav = 0;
  double sample_spacing_m = 0.0;
  double target_rate_bps = 0.0;

  bool operator==(const MissionIdentity&) const = default;
};

MissionIdentity mission_identity(const msg::Registration& sample);

// True when `sample` asks for the mission with `identity` flown on `trajectory`.
bool same_mission(const msg::Registration& sample, const MissionIdentity& identity,
                  const Trajectory& trajectory);

}  // namespace skylink::netsvc
