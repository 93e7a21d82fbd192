// Numbers as text and back, for scenario files. Formatting gives the shortest text that reads
// back to the same double; parsing accepts one whole number and nothing else, so "2.5" is not
// an integer and "10 m" is not a number.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace skylink::config_detail {

// Shortest round-trip decimal text (std::to_chars), with YAML's .nan, .inf and -.inf.
std::string format_double(double value);

// A decimal or scientific number, optionally signed; also YAML's .nan, .inf, -.inf (any case
// spelling the YAML core schema allows).
std::optional<double> parse_double(std::string_view text);

// A decimal integer that fits in int, optionally signed.
std::optional<int> parse_int(std::string_view text);

// A decimal integer in [0, 2^64 - 1], optionally with a leading '+'.
std::optional<std::uint64_t> parse_uint64(std::string_view text);

}  // namespace skylink::config_detail
