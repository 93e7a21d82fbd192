#include "skylink/agent/uav_filter.hpp"

#include <stdexcept>

#include "skylink/agent/uav_ids.hpp"
#include "skylink/dds/uav_id_filter.hpp"
#include "skylink/status.h"

namespace skylink::agent {

UavFilter make_uav_filter(const std::vector<std::uint32_t>& ascending_ids,
                          std::size_t max_parameters) {
  if (ascending_ids.empty()) throw std::invalid_argument("make_uav_filter: no UAVs");
  UavFilter filter{dds::kUavIdFilterClass, dds::kUavIdFilterExpression, {}, true};
  const std::vector<UavIdRange> runs = to_ranges(ascending_ids);
  if (runs.size() > max_parameters) {
    filter.parameters = {dds::format_uav_id_range({ascending_ids.front(), ascending_ids.back()})};
    filter.exact = false;
    return filter;
  }
  filter.parameters = dds::uav_id_filter_parameters(runs);
  return filter;
}

UavFilter make_status_filter(const std::vector<std::uint32_t>& ascending_ids,
                             const dds::RegistrantOctets& registrant) {
  UavFilter filter = make_uav_filter(ascending_ids, kMaxFilterParameters - 2);
  filter.expression = dds::kUavIdAndRegistrantFilterExpression;
  filter.parameters.push_back(
      dds::format_uav_id_range({msg::WRITER_HEARD_UAV_ID, msg::WRITER_HEARD_UAV_ID}));
  filter.parameters.push_back(dds::registrant_filter_parameter(registrant));
  return filter;
}

}  // namespace skylink::agent
