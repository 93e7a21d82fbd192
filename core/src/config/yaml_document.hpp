// Parses scenario text into the root node of its single YAML document, turning every yaml-cpp
// exception into a FieldError that names the source and the line.
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>

#include "skylink/common/field_error.hpp"

namespace skylink::config_detail {

// The document's root (a null node for an empty text or one of only comments), or nullopt
// after adding an error to `errors`. `source` is the file name, or "<text>", used as the
// error's field.
std::optional<YAML::Node> parse_single_document(const std::string& text, const std::string& source,
                                                FieldErrors& errors);

}  // namespace skylink::config_detail
