#include "range_check.hpp"

#include <algorithm>
#include <cmath>

#include "number_text.hpp"

namespace skylink::config_detail {

namespace {

// Built by appending: GCC 12 gives a false -Wrestrict on chains of std::string operator+.
std::string interval(char open, const std::string& low, const std::string& high, char close) {
  std::string text(1, open);
  text += low;
  text += ", ";
  text += high;
  text += close;
  return text;
}

std::string bound(const char* relation, const std::string& limit, const char* suffix) {
  std::string text = relation;
  text += limit;
  text += suffix;
  return text;
}

}  // namespace

bool RangeCheck::positive(std::string_view field, double value) {
  if (std::isfinite(value) && value > 0.0) return true;
  fail(field, format_double(value), "> 0, finite");
  return false;
}

bool RangeCheck::non_negative(std::string_view field, double value) {
  if (std::isfinite(value) && value >= 0.0) return true;
  fail(field, format_double(value), ">= 0, finite");
  return false;
}

bool RangeCheck::at_least(std::string_view field, double value, double low) {
  if (std::isfinite(value) && value >= low) return true;
  fail(field, format_double(value), bound(">= ", format_double(low), ", finite"));
  return false;
}

bool RangeCheck::finite(std::string_view field, double value) {
  if (std::isfinite(value)) return true;
  fail(field, format_double(value), "a finite number");
  return false;
}

bool RangeCheck::closed(std::string_view field, double value, double low, double high) {
  if (value >= low && value <= high) return true;
  fail(field, format_double(value), interval('[', format_double(low), format_double(high), ']'));
  return false;
}

bool RangeCheck::open_closed(std::string_view field, double value, double low, double high) {
  if (value > low && value <= high) return true;
  fail(field, format_double(value), interval('(', format_double(low), format_double(high), ']'));
  return false;
}

bool RangeCheck::integer(std::string_view field, long long value, long long low, long long high) {
  if (value >= low && value <= high) return true;
  fail(field, std::to_string(value), interval('[', std::to_string(low), std::to_string(high), ']'));
  return false;
}

bool RangeCheck::integer_at_least(std::string_view field, long long value, long long low) {
  if (value >= low) return true;
  fail(field, std::to_string(value), bound(">= ", std::to_string(low), ""));
  return false;
}

bool RangeCheck::one_of(std::string_view field, const std::string& value,
                        std::initializer_list<std::string_view> options) {
  std::string allowed;
  for (auto option : options) {
    if (value == option) return true;
    if (!allowed.empty()) allowed += " or ";
    allowed += option;
  }
  fail(field, value, allowed);
  return false;
}

bool RangeCheck::one_of(std::string_view field, double value,
                        std::initializer_list<double> options) {
  std::string allowed = "one of {";
  for (const double option : options) {
    if (std::abs(value - option) <= 1e-9 * std::max(1.0, std::abs(option))) return true;
    allowed += (allowed.size() > 8 ? ", " : "") + format_double(option);
  }
  fail(field, format_double(value), allowed + "}");
  return false;
}

void RangeCheck::fail(std::string_view field, std::string value, std::string allowed) {
  errors_.push_back(FieldError{std::string(field), std::move(value), std::move(allowed)});
}

}  // namespace skylink::config_detail
