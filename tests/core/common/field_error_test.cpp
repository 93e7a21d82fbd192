// Tests of FieldError, format_errors and InputError (common/field_error.hpp).
#include "skylink/common/field_error.hpp"

#include <gtest/gtest.h>

#include <string>

namespace skylink {
namespace {

TEST(FieldError, ToStringWithValueAndAllowed) {
  const FieldError e{"uav.altitude_m", "400", "(22.5, 300]"};
  EXPECT_EQ(e.to_string(), "uav.altitude_m: got 400, allowed (22.5, 300]");
}

TEST(FieldError, ToStringMissingValue) {
  const FieldError e{"cells.csv:1.tilt_deg", "", "a column named tilt_deg"};
  EXPECT_EQ(e.to_string(), "cells.csv:1.tilt_deg: missing, allowed a column named tilt_deg");
}

TEST(FieldError, ToStringWithoutAllowed) {
  const FieldError e{"x", "y", ""};
  EXPECT_EQ(e.to_string(), "x: got y");
}

TEST(FieldError, FormatErrorsOneLineEach) {
  const FieldErrors errors{{"a", "1", "[2, 3]"}, {"b", "", "x"}};
  EXPECT_EQ(format_errors(errors), "a: got 1, allowed [2, 3]\nb: missing, allowed x");
  EXPECT_EQ(format_errors({}), "");
}

TEST(InputError, CarriesEveryError) {
  const InputError error(FieldErrors{{"a", "1", "[2, 3]"}, {"b", "", "x"}});
  ASSERT_EQ(error.errors().size(), 2u);
  EXPECT_EQ(error.errors()[1].field, "b");
  EXPECT_EQ(std::string(error.what()), "a: got 1, allowed [2, 3]\nb: missing, allowed x");
}

}  // namespace
}  // namespace skylink
