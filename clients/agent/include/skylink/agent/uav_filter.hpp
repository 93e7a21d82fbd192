// The content filter of an agent process's readers (option B of docs/dds.md, "Filtering
// choice"): one DDS-SQL expression over uav_id that matches exactly the process's UAVs, so the
// service's writers send no other process's samples to it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace skylink::agent {

// Fast DDS 2.9 carries at most 100 expression parameters (ContentFilterProperty
// AllocationConfiguration::expression_parameters, on both sides of a match).
inline constexpr std::size_t kMaxFilterParameters = 100;

struct UavFilter {
  std::string expression;               // e.g. "(uav_id >= %0 AND uav_id <= %1) OR uav_id = %2"
  std::vector<std::string> parameters;  // e.g. {"1", "10", "20"}
  bool exact = true;  // false: too many runs of ids; the filter is the bounding range
};

// Each run of consecutive ids of `ascending_ids` (non-empty) becomes "uav_id = %i" (one id) or
// "(uav_id >= %i AND uav_id <= %j)", joined by OR. If that needs more than max_parameters
// parameters, the filter is "uav_id >= %0 AND uav_id <= %1" over [min, max] and exact is false
// (the dispatcher then drops the ids in between).
UavFilter make_uav_filter(const std::vector<std::uint32_t>& ascending_ids,
                          std::size_t max_parameters = kMaxFilterParameters);

}  // namespace skylink::agent
