// The content filter of an agent process's readers (option B of docs/dds.md, "Filtering
// choice"): one filter over uav_id that matches exactly the process's UAVs, so the service's
// writers send no other process's samples to it. It uses the Skylink uav_id filter class
// (skylink/dds/uav_id_filter.hpp), one parameter per run of consecutive ids.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "skylink/dds/uav_id_filter.hpp"

namespace skylink::agent {

// Fast DDS 2.9 carries at most 100 expression parameters (ContentFilterProperty
// AllocationConfiguration::expression_parameters, on both sides of a match).
inline constexpr std::size_t kMaxFilterParameters = dds::kMaxUavIdRanges;

struct UavFilter {
  std::string filter_class;             // kUavIdFilterClass
  std::string expression;               // kUavIdFilterExpression
  std::vector<std::string> parameters;  // one run per parameter, e.g. {"1-10", "20"}
  bool exact = true;  // false: too many runs of ids; the filter is the bounding range
};

// Each run of consecutive ids of `ascending_ids` (non-empty) becomes one parameter, "7" or
// "1-10". With more runs than max_parameters the filter is the bounding range [min, max] and
// exact is false (the dispatcher then drops the ids in between).
UavFilter make_uav_filter(const std::vector<std::uint32_t>& ascending_ids,
                          std::size_t max_parameters = kMaxFilterParameters);

// The status reader's filter: the same ids and the hello's (status.idl WRITER_HEARD_UAV_ID),
// and only the answers to `registrant`, this process's registration writer (expression
// kUavIdAndRegistrantFilterExpression; two parameters fewer for the ids).
UavFilter make_status_filter(const std::vector<std::uint32_t>& ascending_ids,
                             const dds::RegistrantOctets& registrant);

}  // namespace skylink::agent
