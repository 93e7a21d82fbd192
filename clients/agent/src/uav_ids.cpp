#include "skylink/agent/uav_ids.hpp"

#include <algorithm>
#include <charconv>
#include <limits>
#include <optional>
#include <string_view>

#include "skylink/common/field_error.hpp"
#include "skylink/status.h"

namespace skylink::agent {
namespace {

constexpr const char* kAllowed =
    "comma-separated uint32 ids up to 4294967294 and ranges a-b with a <= b, e.g. "
    "1-10,20,30-40, no overlaps";
// The uav_id of the service's hello (status.idl) is no UAV's.
constexpr std::uint64_t kLargestUavId = msg::WRITER_HEARD_UAV_ID - 1;

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// A whole item of decimal digits up to kLargestUavId; nothing else ("+1", "1e3", "0x10" fail).
std::optional<std::uint32_t> parse_id(std::string_view text) {
  text = trim(text);
  if (text.empty() ||
      !std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return std::nullopt;
  }
  std::uint64_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || value > kLargestUavId) {
    return std::nullopt;
  }
  return static_cast<std::uint32_t>(value);
}

struct Item {
  UavIdRange range;
  std::string text;
};

}  // namespace

std::vector<std::uint32_t> parse_uav_ids(const std::string& text, const std::string& field) {
  FieldErrors errors;
  std::vector<Item> items;
  if (trim(text).empty()) {
    throw InputError({{field, text, kAllowed}});
  }
  std::string_view rest = text;
  while (true) {
    const std::size_t comma = rest.find(',');
    const std::string_view item = trim(rest.substr(0, comma));
    const std::string item_text(item);
    const std::size_t dash = item.find('-');
    std::optional<std::uint32_t> first, last;
    if (dash == std::string_view::npos) {
      first = last = parse_id(item);
    } else {
      first = parse_id(item.substr(0, dash));
      last = parse_id(item.substr(dash + 1));
    }
    if (item.empty()) {
      errors.push_back(
          {field, text, std::string("an id or range between the commas; ") + kAllowed});
    } else if (!first || !last) {
      errors.push_back({field, item_text, kAllowed});
    } else if (*first > *last) {
      errors.push_back({field, item_text, "a range a-b with a <= b"});
    } else {
      items.push_back({{*first, *last}, item_text});
    }
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  if (!errors.empty()) throw InputError(std::move(errors));

  std::sort(items.begin(), items.end(),
            [](const Item& a, const Item& b) { return a.range.first < b.range.first; });
  std::uint64_t count = 0;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0 && items[i].range.first <= items[i - 1].range.last) {
      errors.push_back({field, items[i - 1].text + " and " + items[i].text,
                        "ids and ranges that do not overlap or repeat"});
    }
    count += std::uint64_t{items[i].range.last} - items[i].range.first + 1;
  }
  if (!errors.empty()) throw InputError(std::move(errors));
  if (count > kMaxUavsPerProcess) {
    throw InputError({{field, text + " (" + std::to_string(count) + " UAVs)",
                       "at most " + std::to_string(kMaxUavsPerProcess) +
                           " UAVs per agent process (the QoS fleet size)"}});
  }

  std::vector<std::uint32_t> ids;
  ids.reserve(static_cast<std::size_t>(count));
  for (const Item& item : items) {
    for (std::uint64_t id = item.range.first; id <= item.range.last; ++id) {
      ids.push_back(static_cast<std::uint32_t>(id));
    }
  }
  return ids;
}

std::vector<UavIdRange> to_ranges(const std::vector<std::uint32_t>& ascending_ids) {
  std::vector<UavIdRange> ranges;
  for (const std::uint32_t id : ascending_ids) {
    if (!ranges.empty() && ranges.back().last != std::numeric_limits<std::uint32_t>::max() &&
        ranges.back().last + 1 == id) {
      ranges.back().last = id;
    } else {
      ranges.push_back({id, id});
    }
  }
  return ranges;
}

std::string format_uav_ids(const std::vector<std::uint32_t>& ascending_ids) {
  std::string text;
  for (const UavIdRange& r : to_ranges(ascending_ids)) {
    if (!text.empty()) text += ',';
    text += std::to_string(r.first);
    if (r.last != r.first) text += '-' + std::to_string(r.last);
  }
  return text;
}

}  // namespace skylink::agent
