#include "number_text.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <limits>

namespace skylink::config_detail {

namespace {

// One leading '+' is allowed; std::from_chars accepts only '-'.
std::string_view strip_plus(std::string_view text) {
  if (text.size() > 1 && text.front() == '+' && text[1] != '-' && text[1] != '+') {
    text.remove_prefix(1);
  }
  return text;
}

// The YAML 1.2 core schema spellings of the special floats.
std::optional<double> parse_special(std::string_view text) {
  constexpr std::array<std::string_view, 3> kNan{".nan", ".NaN", ".NAN"};
  constexpr std::array<std::string_view, 3> kInf{".inf", ".Inf", ".INF"};
  for (auto spelling : kNan) {
    if (text == spelling) return std::numeric_limits<double>::quiet_NaN();
  }
  bool negative = false;
  if (!text.empty() && (text.front() == '+' || text.front() == '-')) {
    negative = text.front() == '-';
    text.remove_prefix(1);
  }
  for (auto spelling : kInf) {
    if (text == spelling) {
      return negative ? -std::numeric_limits<double>::infinity()
                      : std::numeric_limits<double>::infinity();
    }
  }
  return std::nullopt;
}

template <class T>
std::optional<T> parse_whole(std::string_view text) {
  T value{};
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc{} || ptr != end) return std::nullopt;
  return value;
}

}  // namespace

std::string format_double(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  std::array<char, 64> buffer{};
  auto [ptr, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  if (ec != std::errc{}) return "?";
  return std::string(buffer.data(), ptr);
}

std::optional<double> parse_double(std::string_view text) {
  if (auto special = parse_special(text)) return special;
  text = strip_plus(text);
  // from_chars would also take "inf", "nan" and "infinity"; YAML spells those with a dot.
  if (text.empty() || text.find_first_of("iInN") != std::string_view::npos) return std::nullopt;
  return parse_whole<double>(text);
}

std::optional<int> parse_int(std::string_view text) {
  return parse_whole<int>(strip_plus(text));
}

std::optional<std::uint64_t> parse_uint64(std::string_view text) {
  text = strip_plus(text);
  if (!text.empty() && text.front() == '-') return std::nullopt;
  return parse_whole<std::uint64_t>(text);
}

}  // namespace skylink::config_detail
