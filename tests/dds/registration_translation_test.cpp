// Registration <-> core configuration, field by field, and the representation errors that
// translation itself reports.
#include "skylink/dds/registration_translation.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "support/sample_factory.hpp"

namespace skylink::dds {
namespace {

bool has_error_on(const FieldErrors& errors, const std::string& field) {
  for (const FieldError& error : errors) {
    if (error.field == field) {
      return true;
    }
  }
  return false;
}

TEST(RegistrationTranslation, ToCoreCopiesEveryField) {
  const msg::Registration sample = testing::make_registration(42);
  const RegistrationTranslation t = to_core(sample);
  ASSERT_TRUE(t.ok()) << format_errors(t.errors);
  const UavRegistration& r = t.registration;
  EXPECT_EQ(r.uav_id, 42U);
  EXPECT_EQ(r.uav.altitude_m, 120.5);
  EXPECT_EQ(r.uav.v_min_mps, 2.0);
  EXPECT_EQ(r.uav.v_max_mps, 24.0);
  EXPECT_EQ(r.uav.v_step_mps, 0.5);
  EXPECT_EQ(r.uav.a_max_mps2, 4.25);
  EXPECT_EQ(r.mission.seed, 0x1234'5678'9abc'def0ULL + 42);
  EXPECT_EQ(r.mission.path_length_m, 8'000.0);
  EXPECT_EQ(r.mission.segments, 160);
  EXPECT_EQ(r.mission.leg_length_m, 750.0);
  EXPECT_EQ(r.mission.boundary, "redraw");
  EXPECT_EQ(r.mission.sample_spacing_m, 2.5);
  ASSERT_EQ(r.waypoints.size(), 3U);
  EXPECT_EQ(r.waypoints[2].x_m, -80.0);  // -100 + 10 * 2
  EXPECT_EQ(r.waypoints[2].y_m, 40.0);   // 50 - 5 * 2
  EXPECT_EQ(r.prb_uav, 3);
  EXPECT_EQ(r.target_rate_bps, 250'000.0);
}

TEST(RegistrationTranslation, BaseSuppliesThePowerModel) {
  UavConfig base;
  base.power.tip_speed_mps = 99.0;
  const RegistrationTranslation t = to_core(testing::make_registration(1), base);
  EXPECT_EQ(t.registration.uav.power.tip_speed_mps, 99.0);
  EXPECT_EQ(t.registration.uav.altitude_m, 120.5);  // the registration wins where it speaks
}

TEST(RegistrationTranslation, RoundTripThroughCoreIsExact) {
  msg::Registration sample = testing::make_registration(7);
  EXPECT_TRUE(to_dds(to_core(sample).registration) == sample);
  sample.boundary(msg::BOUNDARY_REFLECT);
  sample.waypoints().clear();
  EXPECT_TRUE(to_dds(to_core(sample).registration) == sample);
}

TEST(RegistrationTranslation, UnknownBoundaryCodeIsAFieldError) {
  msg::Registration sample = testing::make_registration(1);
  sample.boundary(7);
  const RegistrationTranslation t = to_core(sample);
  EXPECT_FALSE(t.ok());
  EXPECT_TRUE(has_error_on(t.errors, "registration.boundary")) << format_errors(t.errors);
}

TEST(RegistrationTranslation, MoreWaypointsThanTheBoundIsAFieldError) {
  msg::Registration sample = testing::make_registration(1);
  sample.waypoints().resize(msg::MAX_WAYPOINTS + 1);
  const RegistrationTranslation t = to_core(sample);
  EXPECT_TRUE(has_error_on(t.errors, "registration.waypoints")) << format_errors(t.errors);
  sample.waypoints().resize(msg::MAX_WAYPOINTS);
  EXPECT_TRUE(to_core(sample).ok());
}

TEST(RegistrationTranslation, SegmentCountThatDoesNotFitIsAFieldError) {
  msg::Registration sample = testing::make_registration(1);
  sample.segments(std::numeric_limits<std::uint32_t>::max());
  const RegistrationTranslation t = to_core(sample);
  EXPECT_TRUE(has_error_on(t.errors, "registration.segments")) << format_errors(t.errors);
}

TEST(RegistrationTranslation, ToDdsRefusesWhatTheIdlCannotCarry) {
  UavRegistration r = to_core(testing::make_registration(1)).registration;
  r.mission.boundary = "wrap";
  r.prb_uav = 70'000;
  try {
    to_dds(r);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_TRUE(has_error_on(e.errors(), "mission.boundary")) << e.what();
    EXPECT_TRUE(has_error_on(e.errors(), "link.prb_uav")) << e.what();
  }
}

}  // namespace
}  // namespace skylink::dds
