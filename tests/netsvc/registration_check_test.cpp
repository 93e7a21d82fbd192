// check_registration: every protocol rule names its field; the service's limits on one
// registration (path vertices, samples per segment, served altitudes) and its cost; the
// mission plan and identity.
#include "skylink/netsvc/registration_check.hpp"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "skylink/dds/registration_translation.hpp"
#include "skylink/mission/mission_plan.hpp"
#include "skylink/mission/mission_world.hpp"

namespace skylink::netsvc {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

Scenario base_scenario() {
  Scenario s;
  s.network.area_m = {2000.0, 2000.0};
  s.radio_map.enabled = false;
  s.mission.path_length_m = 300.0;
  s.mission.segments = 6;
  s.mission.leg_length_m = 100.0;
  s.mission.sample_spacing_m = 2.0;
  return s;
}

msg::Registration good_registration(const Scenario& s) {
  dds::UavRegistration r;
  r.uav_id = 3;
  r.uav = s.uav;
  r.mission = s.mission;
  r.prb_uav = 1;
  r.target_rate_bps = 1e5;
  return dds::to_dds(r);
}

msg::Waypoint point(double x, double y) {
  msg::Waypoint w;
  w.x_m(x);
  w.y_m(y);
  return w;
}

// The fields named by the errors of `r`.
std::vector<std::string> fields(const msg::Registration& r) {
  const RegistrationCheck check = check_registration(r, base_scenario());
  std::vector<std::string> out;
  for (const FieldError& e : check.errors) out.push_back(e.field);
  return out;
}

using ::testing::ElementsAre;

TEST(RegistrationCheck, TheScenarioMissionIsValid) {
  const RegistrationCheck check =
      check_registration(good_registration(base_scenario()), base_scenario());
  EXPECT_TRUE(check.ok()) << format_errors(check.errors);
  EXPECT_EQ(check.path_length_m, 300.0);
}

TEST(RegistrationCheck, NotFiniteFieldsAreNamed) {
  msg::Registration r = good_registration(base_scenario());
  r.altitude_m(kNaN);
  EXPECT_THAT(fields(r), ElementsAre("registration.altitude_m"));
  r = good_registration(base_scenario());
  r.v_max_mps(kInf);
  EXPECT_THAT(fields(r), ElementsAre("registration.v_max_mps"));
  r = good_registration(base_scenario());
  r.a_max_mps2(-kInf);
  EXPECT_THAT(fields(r), ElementsAre("registration.a_max_mps2"));
  r = good_registration(base_scenario());
  r.target_rate_bps(kNaN);
  EXPECT_THAT(fields(r), ElementsAre("registration.target_rate_bps"));
  r = good_registration(base_scenario());
  r.path_length_m(kInf);
  EXPECT_THAT(fields(r), ElementsAre("registration.path_length_m"));
}

// 2^32 - 1 keys the service's hello to a registration writer (status.idl): no UAV has it.
TEST(RegistrationCheck, TheHellosUavIdIsRefused) {
  msg::Registration r = good_registration(base_scenario());
  r.uav_id(4294967295u);
  const RegistrationCheck check = check_registration(r, base_scenario());
  ASSERT_EQ(check.errors.size(), 1u);
  EXPECT_EQ(check.errors[0].field, "registration.uav_id");
  EXPECT_EQ(check.errors[0].value, "4294967295");
  EXPECT_EQ(check.errors[0].allowed,
            "[0, 4294967294] (4294967295 is the service's hello, status.idl)");
  r.uav_id(4294967294u);
  EXPECT_TRUE(check_registration(r, base_scenario()).ok());
}

TEST(RegistrationCheck, AltitudeIsInTheModelRange) {
  msg::Registration r = good_registration(base_scenario());
  for (const double bad : {20.0, 22.5, 301.0, -150.0}) {
    r.altitude_m(bad);
    const RegistrationCheck check = check_registration(r, base_scenario());
    ASSERT_EQ(check.errors.size(), 1u) << bad;
    EXPECT_EQ(check.errors[0].field, "registration.altitude_m");
    EXPECT_EQ(check.errors[0].allowed, "(22.5, 300] (TR 36.777 UMa-AV)");
  }
  for (const double good : {22.6, 300.0}) {
    r.altitude_m(good);
    EXPECT_TRUE(check_registration(r, base_scenario()).ok()) << good;
  }
}

TEST(RegistrationCheck, SpeedSet) {
  msg::Registration r = good_registration(base_scenario());
  r.v_min_mps(12.0);
  r.v_max_mps(10.0);
  EXPECT_THAT(fields(r), ElementsAre("registration.v_max_mps"));
  r = good_registration(base_scenario());
  r.v_min_mps(0.0);
  EXPECT_THAT(fields(r), ElementsAre("registration.v_min_mps"));
  for (const double dv : {0.0, -1.0}) {
    r = good_registration(base_scenario());
    r.v_step_mps(dv);
    EXPECT_THAT(fields(r), ElementsAre("registration.v_step_mps")) << dv;
  }
  r = good_registration(base_scenario());
  r.v_step_mps(1e-6);  // 3e7 speeds: the resource guard
  EXPECT_THAT(fields(r), ElementsAre("registration.v_step_mps"));
  r = good_registration(base_scenario());
  r.v_min_mps(5.0);
  r.v_max_mps(5.0);  // a one-speed set is fine
  EXPECT_TRUE(check_registration(r, base_scenario()).ok());
  r.a_max_mps2(0.0);
  EXPECT_THAT(fields(r), ElementsAre("registration.a_max_mps2"));
}

TEST(RegistrationCheck, PathSegmentsAndSampling) {
  msg::Registration r = good_registration(base_scenario());
  r.path_length_m(0.0);
  EXPECT_THAT(fields(r), ElementsAre("registration.path_length_m"));
  r = good_registration(base_scenario());
  r.segments(0);
  EXPECT_THAT(fields(r), ElementsAre("registration.segments"));
  r = good_registration(base_scenario());
  r.sample_spacing_m(50.1);  // segments of 300 / 6 = 50 m
  const RegistrationCheck check = check_registration(r, base_scenario());
  ASSERT_EQ(check.errors.size(), 1u);
  EXPECT_EQ(check.errors[0].field, "registration.sample_spacing_m");
  EXPECT_EQ(check.errors[0].allowed, "(0, 50] (path / segments)");
  r.sample_spacing_m(50.0);
  EXPECT_TRUE(check_registration(r, base_scenario()).ok());
  r = good_registration(base_scenario());
  r.leg_length_m(0.0);
  EXPECT_THAT(fields(r), ElementsAre("registration.leg_length_m"));
  r = good_registration(base_scenario());
  r.boundary(7);
  EXPECT_THAT(fields(r), ElementsAre("registration.boundary"));
}

TEST(RegistrationCheck, LinkValues) {
  msg::Registration r = good_registration(base_scenario());
  r.prb_uav(0);
  EXPECT_THAT(fields(r), ElementsAre("registration.prb_uav"));
  r.prb_uav(51);  // prb_total = 50 (paper Table I)
  EXPECT_THAT(fields(r), ElementsAre("registration.prb_uav"));
  r.prb_uav(50);
  EXPECT_TRUE(check_registration(r, base_scenario()).ok());
  r.target_rate_bps(0.0);
  EXPECT_THAT(fields(r), ElementsAre("registration.target_rate_bps"));
}

TEST(RegistrationCheck, Waypoints) {
  msg::Registration r = good_registration(base_scenario());
  // RD fields are ignored with an explicit path, even nonsense ones.
  r.path_length_m(0.0);
  r.leg_length_m(kNaN);
  r.boundary(9);
  r.waypoints().push_back(point(0.0, 0.0));
  r.waypoints().push_back(point(300.0, 0.0));
  RegistrationCheck check = check_registration(r, base_scenario());
  EXPECT_TRUE(check.ok()) << format_errors(check.errors);
  EXPECT_EQ(check.path_length_m, 300.0);

  r.waypoints().resize(1);
  EXPECT_THAT(fields(r), ElementsAre("registration.waypoints"));
  r.waypoints() = {point(5.0, 5.0), point(5.0, 5.0)};  // zero path length
  EXPECT_THAT(fields(r), ElementsAre("registration.waypoints"));
  r.waypoints() = {point(0.0, 0.0), point(kNaN, 1.0)};
  EXPECT_THAT(fields(r), ElementsAre("registration.waypoints[1]"));
  r.waypoints().assign(msg::MAX_WAYPOINTS + 1, point(0.0, 0.0));
  for (std::size_t i = 0; i < r.waypoints().size(); ++i) r.waypoints()[i].x_m(double(i));
  check = check_registration(r, base_scenario());
  ASSERT_EQ(check.errors.size(), 1u) << format_errors(check.errors);
  EXPECT_EQ(check.errors[0].field, "registration.waypoints");
  EXPECT_EQ(check.errors[0].value, "1025 points");
}

TEST(RegistrationCheck, SeveralErrorsAtOnce) {
  msg::Registration r = good_registration(base_scenario());
  r.altitude_m(301.0);
  r.v_step_mps(0.0);
  r.prb_uav(0);
  EXPECT_THAT(fields(r), ElementsAre("registration.altitude_m", "registration.v_step_mps",
                                     "registration.prb_uav"));
}

// The one error of `check`, which must be about `field`.
FieldError only_error(const RegistrationCheck& check, const std::string& field) {
  EXPECT_EQ(check.errors.size(), 1u) << format_errors(check.errors);
  if (check.errors.empty()) return {};
  EXPECT_EQ(check.errors[0].field, field);
  return check.errors[0];
}

TEST(RegistrationLimits, SamplesOfOneSegment) {
  RegistrationLimits limits;
  limits.max_segment_samples = 100;
  msg::Registration r = good_registration(base_scenario());  // segments of 300 / 6 = 50 m
  r.sample_spacing_m(0.5);                                   // 100 samples a segment
  EXPECT_TRUE(check_registration(r, base_scenario(), limits).ok());
  EXPECT_EQ(registration_cost_samples(r), 100u);
  r.sample_spacing_m(std::nextafter(0.5, 0.0));  // just over 100
  const FieldError e =
      only_error(check_registration(r, base_scenario(), limits), "registration.sample_spacing_m");
  EXPECT_EQ(e.value, "0.49999999999999994");
  EXPECT_EQ(e.allowed,
            "[0.5, 50] (at most 100 link samples per segment, service.max_segment_samples)");

  // An explicit path: its polyline length, here 300 m as well.
  r.waypoints() = {point(0.0, 0.0), point(200.0, 0.0), point(200.0, 100.0)};
  EXPECT_EQ(registration_cost_samples(r), 101u);
  only_error(check_registration(r, base_scenario(), limits), "registration.sample_spacing_m");
  r.sample_spacing_m(0.5);
  EXPECT_TRUE(check_registration(r, base_scenario(), limits).ok());

  // The default bound, 5000 samples: 1 cm on 50 m segments, not less.
  r = good_registration(base_scenario());
  EXPECT_EQ(registration_cost_samples(r), 25u);  // the scenario's mission: 50 m / 2 m
  r.sample_spacing_m(0.01);
  EXPECT_TRUE(check_registration(r, base_scenario()).ok());
  r.sample_spacing_m(0.0099);
  EXPECT_NE(only_error(check_registration(r, base_scenario()), "registration.sample_spacing_m")
                .allowed.find("at most 5000 link samples per segment"),
            std::string::npos);
}

TEST(RegistrationLimits, TheIssuesLongSegmentIsRefused) {
  // 10^8 samples, all in one segment: within the old per-path guard.
  msg::Registration r = good_registration(base_scenario());
  r.path_length_m(1e5);
  r.leg_length_m(1e5);
  r.segments(1);
  r.sample_spacing_m(1e-3);
  EXPECT_EQ(registration_cost_samples(r), 100'000'000u);
  only_error(check_registration(r, base_scenario()), "registration.sample_spacing_m");
}

TEST(RegistrationLimits, VerticesOfTheRandomDirectionPath) {
  const Scenario s = base_scenario();  // a 2000 m x 2000 m area, legs of 100 m
  RegistrationLimits limits;
  limits.max_path_vertices = 35;
  // 4 + L (3 / 100 + 1 / 2000 + 1 / 2000) <= 35
  const double max_path_m = 31.0 / (3.0 / 100.0 + 1.0 / 2000.0 + 1.0 / 2000.0);
  EXPECT_NEAR(max_path_m, 1000.0, 1e-9);
  msg::Registration r = good_registration(s);
  r.path_length_m(max_path_m);
  EXPECT_TRUE(check_registration(r, s, limits).ok())
      << format_errors(check_registration(r, s, limits).errors);
  r.path_length_m(std::nextafter(max_path_m, 2.0 * max_path_m));
  const FieldError e = only_error(check_registration(r, s, limits), "registration.path_length_m");
  EXPECT_EQ(e.value, fmt::format("{}", r.path_length_m()));
  EXPECT_EQ(e.allowed, fmt::format("(0, {}] for leg_length_m 100 in a 2000 x 2000 m area (at "
                                   "most 35 path vertices, service.max_path_vertices)",
                                   max_path_m));

  r.path_length_m(900.0);
  EXPECT_EQ(registration_path_vertices(r, s.network.area_m), 32u);  // 4 + 900 * 0.031 = 31.9

  // The issue's million legs, and one leg bouncing between the edges 5 * 10^8 times: the
  // default bound refuses both (the old guard counted only legs).
  r = good_registration(s);
  r.path_length_m(1e6);
  r.leg_length_m(1.0);
  r.segments(1000);
  r.sample_spacing_m(1.0);
  only_error(check_registration(r, s), "registration.path_length_m");
  r.path_length_m(1e12);
  r.leg_length_m(1e12);
  r.segments(1);
  r.sample_spacing_m(1e12);
  only_error(check_registration(r, s), "registration.path_length_m");
}

TEST(RegistrationLimits, TheVertexBoundHoldsForBuiltPaths) {
  // Short legs (the leg term), and long legs in a small area: most vertices are reflections
  // or cuts at the edges (the area term).
  Scenario s = base_scenario();
  s.mission.path_length_m = 1e5;
  s.mission.segments = 100;
  s.mission.sample_spacing_m = 10.0;
  const MissionWorld world(s);
  RegistrationLimits limits;
  limits.max_path_vertices = kMaxPathVertices;
  for (const double leg_m : {50.0, 1e3, 1e5}) {
    for (const char* boundary : {"reflect", "redraw"}) {
      s.mission.leg_length_m = leg_m;
      s.mission.boundary = boundary;
      for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        s.mission.seed = seed;
        const msg::Registration r = good_registration(s);
        const RegistrationCheck check = check_registration(r, s, limits);
        ASSERT_TRUE(check.ok()) << format_errors(check.errors);
        const MissionPlan plan = make_registration_plan(world, check.registration);
        EXPECT_LE(plan.trajectory->vertices().size(),
                  registration_path_vertices(r, s.network.area_m))
            << "leg " << leg_m << " m, " << boundary << ", seed " << seed;
      }
    }
  }
}

TEST(RegistrationLimits, PointsOfAnExplicitPath) {
  RegistrationLimits limits;
  limits.max_path_vertices = 16;
  msg::Registration r = good_registration(base_scenario());
  for (int i = 0; i < 16; ++i) r.waypoints().push_back(point(20.0 * i, 0.0));
  EXPECT_TRUE(check_registration(r, base_scenario(), limits).ok());
  EXPECT_EQ(registration_path_vertices(r, base_scenario().network.area_m), 16u);
  r.waypoints().push_back(point(320.0, 0.0));
  const FieldError e =
      only_error(check_registration(r, base_scenario(), limits), "registration.waypoints");
  EXPECT_EQ(e.value, "17 points");
  EXPECT_EQ(e.allowed, "2 to 16 points (service.max_path_vertices)");
  // The default bound holds the protocol's longest path.
  r.waypoints().assign(msg::MAX_WAYPOINTS, point(0.0, 0.0));
  for (std::size_t i = 0; i < r.waypoints().size(); ++i) r.waypoints()[i].x_m(double(i));
  EXPECT_TRUE(check_registration(r, base_scenario()).ok());
}

TEST(RegistrationLimits, OnlyTheServedAltitudes) {
  RegistrationLimits limits;
  limits.altitudes_m = {150.0, 120.0};
  msg::Registration r = good_registration(base_scenario());
  for (const double served : {150.0, 120.0}) {
    r.altitude_m(served);
    EXPECT_TRUE(check_registration(r, base_scenario(), limits).ok()) << served;
  }
  r.altitude_m(150.001);
  const FieldError e =
      only_error(check_registration(r, base_scenario(), limits), "registration.altitude_m");
  EXPECT_EQ(e.value, "150.001");
  EXPECT_EQ(e.allowed, "one of [150, 120] (service.altitudes_m, the altitudes with a radio map)");
  EXPECT_EQ(e.to_string(),
            "registration.altitude_m: got 150.001, allowed one of [150, 120] "
            "(service.altitudes_m, the altitudes with a radio map)");
  // Out of the model's range the range is the one error.
  r.altitude_m(301.0);
  EXPECT_EQ(
      only_error(check_registration(r, base_scenario(), limits), "registration.altitude_m").allowed,
      "(22.5, 300] (TR 36.777 UMa-AV)");
  // No served list (no radio map): every altitude of the model.
  r.altitude_m(150.001);
  EXPECT_TRUE(check_registration(r, base_scenario(), RegistrationLimits{}).ok());
}

TEST(RegistrationLimits, FromTheServiceConfiguration) {
  NetsvcConfig config;  // the paper scenario, radio map on, at 150 m
  config.service.max_path_vertices = 100;
  config.service.max_segment_samples = 7;
  RegistrationLimits limits = registration_limits(config);
  EXPECT_EQ(limits.max_path_vertices, 100u);
  EXPECT_EQ(limits.max_segment_samples, 7u);
  EXPECT_EQ(limits.altitudes_m, (std::vector<double>{150.0}));  // the scenario's altitude
  config.service.altitudes_m = {100.0, 200.0};
  EXPECT_EQ(registration_limits(config).altitudes_m, (std::vector<double>{100.0, 200.0}));
  config.scenario.radio_map.enabled = false;  // the exact model: no altitude rule
  EXPECT_TRUE(registration_limits(config).altitudes_m.empty());
  // The defaults are the service section's.
  const RegistrationLimits defaults;
  EXPECT_EQ(defaults.max_path_vertices, ServiceConfig{}.max_path_vertices);
  EXPECT_EQ(defaults.max_segment_samples, ServiceConfig{}.max_segment_samples);
}

TEST(RegistrationCost, SaturatesForWhatTheCheckRefuses) {
  constexpr std::uint64_t kMax = std::numeric_limits<std::uint64_t>::max();
  const Scenario s = base_scenario();
  msg::Registration r = good_registration(s);
  EXPECT_EQ(registration_path_vertices(r, s.network.area_m), 14u);  // 4 + 300 * 0.031
  r.segments(0);
  EXPECT_EQ(registration_cost_samples(r), kMax);
  r = good_registration(s);
  r.sample_spacing_m(kNaN);
  EXPECT_EQ(registration_cost_samples(r), kMax);
  r = good_registration(s);
  r.leg_length_m(0.0);
  EXPECT_EQ(registration_path_vertices(r, s.network.area_m), kMax);
  r.path_length_m(kInf);
  r.leg_length_m(1.0);
  EXPECT_EQ(registration_path_vertices(r, s.network.area_m), kMax);
}

TEST(RegistrationPlan, EqualsTheScenarioMission) {
  Scenario s = base_scenario();
  s.mission.seed = 99;
  msg::Registration r = good_registration(s);
  const RegistrationCheck check = check_registration(r, s);
  ASSERT_TRUE(check.ok());
  const MissionWorld world(s);
  const MissionPlan plan = make_registration_plan(world, check.registration);
  const MissionPlan expected = make_mission_plan(s, 99);
  ASSERT_EQ(plan.trajectory->vertices().size(), expected.trajectory->vertices().size());
  for (std::size_t i = 0; i < plan.trajectory->vertices().size(); ++i) {
    EXPECT_EQ(plan.trajectory->vertices()[i].x_m, expected.trajectory->vertices()[i].x_m);
    EXPECT_EQ(plan.trajectory->vertices()[i].y_m, expected.trajectory->vertices()[i].y_m);
  }
  EXPECT_EQ(plan.speeds_mps, expected.speeds_mps);
  EXPECT_EQ(plan.segments, expected.segments);
  EXPECT_EQ(plan.altitude_m, expected.altitude_m);
  EXPECT_EQ(plan.a_max_mps2, expected.a_max_mps2);
  EXPECT_EQ(plan.sample_spacing_m, expected.sample_spacing_m);
  EXPECT_EQ(plan.seed, expected.seed);
}

TEST(RegistrationPlan, TheRegistrationChoosesTheUavAndTheMission) {
  const Scenario s = base_scenario();
  msg::Registration r = good_registration(s);
  r.altitude_m(80.0);
  r.v_min_mps(2.0);
  r.v_max_mps(8.0);
  r.v_step_mps(2.0);
  r.a_max_mps2(1.5);
  r.segments(3);
  r.waypoints() = {point(-100.0, 0.0), point(100.0, 0.0), point(100.0, 100.0)};
  const RegistrationCheck check = check_registration(r, s);
  ASSERT_TRUE(check.ok()) << format_errors(check.errors);
  const MissionPlan plan = make_registration_plan(MissionWorld(s), check.registration);
  EXPECT_EQ(plan.altitude_m, 80.0);
  EXPECT_EQ(plan.speeds_mps, (std::vector<double>{2.0, 4.0, 6.0, 8.0}));
  EXPECT_EQ(plan.a_max_mps2, 1.5);
  EXPECT_EQ(plan.segments, 3u);
  EXPECT_EQ(plan.trajectory->length_m(), 300.0);  // 200 m + 100 m
  EXPECT_EQ(plan.initial_speed_mps, 2.0);
}

TEST(MissionIdentity, SameMissionComparesWhatIsFlown) {
  const Scenario s = base_scenario();
  const MissionWorld world(s);
  msg::Registration r = good_registration(s);
  const RegistrationCheck check = check_registration(r, s);
  const MissionPlan plan = make_registration_plan(world, check.registration);
  const MissionIdentity id = mission_identity(r);
  EXPECT_TRUE(same_mission(r, id, *plan.trajectory));
  msg::Registration other = r;
  other.altitude_m(r.altitude_m() + 1.0);
  EXPECT_FALSE(same_mission(other, id, *plan.trajectory));
  other = r;
  other.rd_seed(r.rd_seed() + 1);
  EXPECT_FALSE(same_mission(other, id, *plan.trajectory));

  msg::Registration explicit_path = r;
  explicit_path.waypoints() = {point(0.0, 0.0), point(300.0, 0.0)};
  const RegistrationCheck path_check = check_registration(explicit_path, s);
  ASSERT_TRUE(path_check.ok());
  const MissionPlan path_plan = make_registration_plan(world, path_check.registration);
  const MissionIdentity path_id = mission_identity(explicit_path);
  msg::Registration same_path = explicit_path;
  same_path.rd_seed(12345);  // ignored with waypoints
  EXPECT_TRUE(same_mission(same_path, path_id, *path_plan.trajectory));
  msg::Registration moved = explicit_path;
  moved.waypoints()[1].y_m(1.0);
  EXPECT_FALSE(same_mission(moved, path_id, *path_plan.trajectory));
  EXPECT_FALSE(same_mission(r, path_id, *path_plan.trajectory));
}

}  // namespace
}  // namespace skylink::netsvc
