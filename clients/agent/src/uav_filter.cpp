#include "skylink/agent/uav_filter.hpp"

#include <stdexcept>

#include "skylink/agent/uav_ids.hpp"

namespace skylink::agent {
namespace {

// Built by appending: GCC 12 warns (-Wrestrict, a known false positive) on "%" + to_string().
std::string param(std::size_t index) {
  std::string text(1, '%');
  text.append(std::to_string(index));
  return text;
}

UavFilter bounding(std::uint32_t first, std::uint32_t last, bool exact) {
  return {"uav_id >= %0 AND uav_id <= %1", {std::to_string(first), std::to_string(last)}, exact};
}

}  // namespace

UavFilter make_uav_filter(const std::vector<std::uint32_t>& ascending_ids,
                          std::size_t max_parameters) {
  if (ascending_ids.empty()) throw std::invalid_argument("make_uav_filter: no UAVs");
  const std::vector<UavIdRange> ranges = to_ranges(ascending_ids);
  if (ranges.size() == 1) return bounding(ranges[0].first, ranges[0].last, true);

  UavFilter filter;
  for (const UavIdRange& r : ranges) {
    if (!filter.expression.empty()) filter.expression += " OR ";
    const std::size_t i = filter.parameters.size();
    if (r.first == r.last) {
      filter.expression += "uav_id = " + param(i);
      filter.parameters.push_back(std::to_string(r.first));
    } else {
      filter.expression += "(uav_id >= " + param(i) + " AND uav_id <= " + param(i + 1) + ")";
      filter.parameters.push_back(std::to_string(r.first));
      filter.parameters.push_back(std::to_string(r.last));
    }
    if (filter.parameters.size() > max_parameters) {
      return bounding(ascending_ids.front(), ascending_ids.back(), false);
    }
  }
  return filter;
}

}  // namespace skylink::agent
