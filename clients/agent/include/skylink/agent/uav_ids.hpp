// The UAVs one agent process hosts, as given on the command line: "1-500", "1-10,20,30-40".
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "skylink/dds/uav_id_filter.hpp"

namespace skylink::agent {

// The QoS profiles size every endpoint for 10,000 UAV instances (deploy/config/skylink_qos.xml);
// one process hosts at most that many.
inline constexpr std::size_t kMaxUavsPerProcess = 10'000;

// An inclusive run of ids: the same type as the uav_id filter's ranges.
using UavIdRange = dds::UavIdRange;

// Parses a comma-separated list of ids and inclusive ranges "a-b" (a <= b) of uint32 ids into
// the ascending list of ids. Throws InputError naming `field`, the offending item and what is
// allowed, for: an empty list or item, a non-number, a descending range ("5-1"), an id beyond
// uint32, items that overlap or repeat ("1-10,5"), more than kMaxUavsPerProcess ids.
std::vector<std::uint32_t> parse_uav_ids(const std::string& text,
                                         const std::string& field = "--uavs");

// The maximal runs of consecutive ids of an ascending list: {1,2,3,7} -> {1-3, 7-7}.
std::vector<UavIdRange> to_ranges(const std::vector<std::uint32_t>& ascending_ids);

// "1-3,7" for {1,2,3,7}; "" for none. The form parse_uav_ids reads.
std::string format_uav_ids(const std::vector<std::uint32_t>& ascending_ids);

}  // namespace skylink::agent
