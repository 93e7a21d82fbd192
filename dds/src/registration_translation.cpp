#include "skylink/dds/registration_translation.hpp"

#include <limits>
#include <string>

namespace skylink::dds {

namespace {

constexpr const char* kReflect = "reflect";
constexpr const char* kRedraw = "redraw";

}  // namespace

RegistrationTranslation to_core(const msg::Registration& sample, const UavConfig& base) {
  RegistrationTranslation out;
  UavRegistration& r = out.registration;
  r.uav_id = sample.uav_id();

  r.uav = base;
  r.uav.altitude_m = sample.altitude_m();
  r.uav.v_min_mps = sample.v_min_mps();
  r.uav.v_max_mps = sample.v_max_mps();
  r.uav.v_step_mps = sample.v_step_mps();
  r.uav.a_max_mps2 = sample.a_max_mps2();

  r.mission.seed = sample.rd_seed();
  r.mission.path_length_m = sample.path_length_m();
  if (sample.segments() > static_cast<std::uint32_t>(std::numeric_limits<int>::max())) {
    out.errors.push_back({"registration.segments", std::to_string(sample.segments()),
                          "[0, " + std::to_string(std::numeric_limits<int>::max()) + "]"});
  } else {
    r.mission.segments = static_cast<int>(sample.segments());
  }
  r.mission.leg_length_m = sample.leg_length_m();
  if (sample.boundary() == msg::BOUNDARY_REFLECT) {
    r.mission.boundary = kReflect;
  } else if (sample.boundary() == msg::BOUNDARY_REDRAW) {
    r.mission.boundary = kRedraw;
  } else {
    out.errors.push_back({"registration.boundary", std::to_string(unsigned{sample.boundary()}),
                          "0 (reflect) or 1 (redraw)"});
  }
  r.mission.sample_spacing_m = sample.sample_spacing_m();

  // Fast DDS 2.9 / fastddsgen 2.3 do not enforce sequence bounds when (de)serialising, so a
  // peer can send more waypoints than the IDL allows: refuse them here.
  const auto& waypoints = sample.waypoints();
  if (waypoints.size() > msg::MAX_WAYPOINTS) {
    out.errors.push_back({"registration.waypoints", std::to_string(waypoints.size()) + " points",
                          "at most " + std::to_string(msg::MAX_WAYPOINTS) + " points"});
  } else {
    r.waypoints.reserve(waypoints.size());
    for (const msg::Waypoint& point : waypoints) {
      r.waypoints.push_back({point.x_m(), point.y_m()});
    }
  }

  r.prb_uav = sample.prb_uav();
  r.target_rate_bps = sample.target_rate_bps();
  return out;
}

msg::Registration to_dds(const UavRegistration& registration) {
  FieldErrors errors;
  msg::Registration sample;
  sample.uav_id(registration.uav_id);

  sample.altitude_m(registration.uav.altitude_m);
  sample.v_min_mps(registration.uav.v_min_mps);
  sample.v_max_mps(registration.uav.v_max_mps);
  sample.v_step_mps(registration.uav.v_step_mps);
  sample.a_max_mps2(registration.uav.a_max_mps2);

  const MissionConfig& mission = registration.mission;
  sample.rd_seed(mission.seed);
  sample.path_length_m(mission.path_length_m);
  if (mission.segments < 0) {
    errors.push_back({"mission.segments", std::to_string(mission.segments), ">= 0"});
  } else {
    sample.segments(static_cast<std::uint32_t>(mission.segments));
  }
  sample.leg_length_m(mission.leg_length_m);
  if (mission.boundary == kReflect) {
    sample.boundary(msg::BOUNDARY_REFLECT);
  } else if (mission.boundary == kRedraw) {
    sample.boundary(msg::BOUNDARY_REDRAW);
  } else {
    errors.push_back({"mission.boundary", mission.boundary, "reflect or redraw"});
  }
  sample.sample_spacing_m(mission.sample_spacing_m);

  if (registration.waypoints.size() > msg::MAX_WAYPOINTS) {
    errors.push_back({"mission.waypoints",
                      std::to_string(registration.waypoints.size()) + " points",
                      "at most " + std::to_string(msg::MAX_WAYPOINTS) + " points"});
  } else {
    sample.waypoints().reserve(registration.waypoints.size());
    for (const Point2& point : registration.waypoints) {
      msg::Waypoint waypoint;
      waypoint.x_m(point.x_m);
      waypoint.y_m(point.y_m);
      sample.waypoints().push_back(waypoint);
    }
  }

  if (registration.prb_uav < 0 ||
      registration.prb_uav > std::numeric_limits<std::uint16_t>::max()) {
    errors.push_back({"link.prb_uav", std::to_string(registration.prb_uav), "[0, 65535]"});
  } else {
    sample.prb_uav(static_cast<std::uint16_t>(registration.prb_uav));
  }
  sample.target_rate_bps(registration.target_rate_bps);

  if (!errors.empty()) {
    throw InputError(std::move(errors));
  }
  return sample;
}

}  // namespace skylink::dds
