#include "skylink/common/field_error.hpp"

namespace skylink {

std::string FieldError::to_string() const {
  std::string text = field + ": ";
  text += value.empty() ? std::string("missing") : "got " + value;
  if (!allowed.empty()) text += ", allowed " + allowed;
  return text;
}

std::string format_errors(const FieldErrors& errors) {
  std::string text;
  for (const auto& error : errors) {
    if (!text.empty()) text += '\n';
    text += error.to_string();
  }
  return text;
}

InputError::InputError(FieldErrors errors)
    : errors_(std::move(errors)), message_(format_errors(errors_)) {}

}  // namespace skylink
