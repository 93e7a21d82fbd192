// Range checks that append a FieldError naming the field, the value and the allowed range.
// Every check fails on NaN and, where the range is open-ended, on infinities: the comparisons
// are written so that a NaN never passes. Each returns whether the value passed, so a
// cross-field check can skip a partner that is already reported.
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>

#include "skylink/common/field_error.hpp"

namespace skylink::config_detail {

class RangeCheck {
 public:
  explicit RangeCheck(FieldErrors& errors) : errors_(errors) {}

  bool positive(std::string_view field, double value);              // finite, > 0
  bool non_negative(std::string_view field, double value);          // finite, >= 0
  bool at_least(std::string_view field, double value, double low);  // finite, >= low
  bool finite(std::string_view field, double value);
  bool closed(std::string_view field, double value, double low, double high);       // [low, high]
  bool open_closed(std::string_view field, double value, double low, double high);  // (low, high]
  bool integer(std::string_view field, long long value, long long low, long long high);
  bool integer_at_least(std::string_view field, long long value, long long low);
  bool one_of(std::string_view field, const std::string& value,
              std::initializer_list<std::string_view> options);
  // A value from a standard's enumeration (equal within 1e-9 relative), such as TS 36.331's
  // TimeToTrigger set.
  bool one_of(std::string_view field, double value, std::initializer_list<double> options);

  // Adds an error as given, for checks that fit none of the shapes above.
  void fail(std::string_view field, std::string value, std::string allowed);

 private:
  FieldErrors& errors_;
};

}  // namespace skylink::config_detail
