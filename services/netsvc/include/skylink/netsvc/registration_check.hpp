// The service's checks of a Registration (docs/dds.md, "Service", rejection rules) and the
// mission it asks for. Every field is checked: NaN and infinities, altitude in (22.5, 300],
// v_min > 0, v_min <= v_max, dv > 0, a_max > 0, path > 0, segments >= 1, spacing in
// (0, path / segments], 2..MAX_WAYPOINTS waypoints when given, prb_uav in [1, prb_total],
// target rate > 0; plus resource guards that refuse a mission the service could not hold.
#pragma once

#include <cstdint>

#include "skylink/common/field_error.hpp"
#include "skylink/config/scenario.hpp"
#include "skylink/dds/registration_translation.hpp"
#include "skylink/mission/mission_plan.hpp"
#include "skylink/mission/mission_world.hpp"

namespace skylink::netsvc {

// Resource guards: far above any sensible mission, low enough that one registration cannot
// make the service allocate or loop without bound.
inline constexpr double kMaxSpeeds = 1e4;  // speeds in the set
inline constexpr std::uint32_t kMaxSegments = 1'000'000;
inline constexpr double kMaxPathSamples = 1e8;  // link samples along the path
inline constexpr double kMaxRdLegs = 1e6;       // legs of a random-direction path

struct RegistrationCheck {
  dds::UavRegistration registration;  // meaningful when errors is empty
  double path_length_m = 0.0;         // what is flown: the RD length or the waypoint polyline's
  FieldErrors errors;                 // field names "registration.<field>"
  bool ok() const { return errors.empty(); }
};

// `base` gives what a Registration does not carry: the power model and prb_total.
RegistrationCheck check_registration(const msg::Registration& sample, const Scenario& base);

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
