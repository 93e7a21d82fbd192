// Small pieces of YAML text: a bounded one-line rendering of any node (for error messages)
// and double-quoted strings (for the emitter).
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <string>
#include <string_view>

namespace skylink::config_detail {

// Flow-style text of `node`, cut after about `max_chars` characters with "...". Bounded in time
// even for alias-heavy or self-referencing documents, which a full emit is not.
std::string node_text(const YAML::Node& node, std::size_t max_chars = 80);

// `text` as a YAML double-quoted scalar that reads back byte for byte.
std::string quote_yaml(std::string_view text);

}  // namespace skylink::config_detail
