// Minimal CSV helpers for Skylink's own numeric tables (no quoting: fields never hold commas).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace skylink {

std::vector<std::string> split_csv_line(const std::string& line);  // trims spaces and '\r'
std::string join_csv(const std::vector<std::string>& fields);
std::optional<double> parse_csv_number(const std::string& field);  // whole field must parse

// The shortest text that reads back to exactly the same double (std::to_chars), e.g. "0.1".
std::string format_number(double value);

}  // namespace skylink
