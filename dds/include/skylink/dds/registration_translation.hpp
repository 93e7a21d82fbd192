// Registration (DDS) <-> the core configuration of one UAV. This is the only place where the
// DDS registration type meets core types (DDS types are translated into core types at this edge only).
//
// Translation checks representation only (an unknown boundary code, a count that does not
// fit, more waypoints than the IDL bound); the ranges (altitude, speeds, NaN) are checked by
// the service with core's validators.
#pragma once

#include <cstdint>
#include <vector>

#include "skylink/common/field_error.hpp"
#include "skylink/config/scenario.hpp"
#include "skylink/mobility/trajectory.hpp"
#include "skylink/registration.h"

namespace skylink::dds {

// What one Registration asks for, in core terms.
struct UavRegistration {
  std::uint32_t uav_id = 0;
  UavConfig uav;  // altitude, speed set, a_max; the power model stays the scenario's
  MissionConfig mission;
  std::vector<Point2> waypoints;       // explicit path; empty = the random-direction trajectory
  int prb_uav = 1;                     // n_u [PRB]
  double target_rate_bps = 100'000.0;  // r_t
};

struct RegistrationTranslation {
  UavRegistration registration;  // meaningful only when errors is empty
  FieldErrors errors;            // field names are "registration.<field>"
  bool ok() const { return errors.empty(); }
};

// `base` supplies what a Registration does not carry (the UAV's power model).
RegistrationTranslation to_core(const msg::Registration& sample, const UavConfig& base = {});

// The Registration an agent publishes for `registration`. Throws InputError for a boundary
// rule other than "reflect"/"redraw", a negative segment count or PRB count out of uint16,
// or more waypoints than msg::MAX_WAYPOINTS.
msg::Registration to_dds(const UavRegistration& registration);

}  // namespace skylink::dds
