// A problem found in user input: which field, what value it had, and what is allowed.
// Parsers and validators collect these and report them all at once.
#pragma once

#include <string>
#include <vector>

namespace skylink {

struct FieldError {
  std::string field;    // dotted path, e.g. "uav.altitude_m" or "cells.csv:12.azimuth_deg"
  std::string value;    // the offending value as text ("" when the field is missing)
  std::string allowed;  // what would have been accepted, e.g. "(22.5, 300]"

  std::string to_string() const;
};

using FieldErrors = std::vector<FieldError>;

// One line per error, for logs and CLI error output.
std::string format_errors(const FieldErrors& errors);

// Thrown at the edge of a program when input cannot be used; carries every error found.
class InputError : public std::exception {
 public:
  explicit InputError(FieldErrors errors);
  const char* what() const noexcept override { return message_.c_str(); }
  const FieldErrors& errors() const { return errors_; }

 private:
  FieldErrors errors_;
  std::string message_;
};

}  // namespace skylink
