// skylink-monitor list: the Skylink topics with their remote writers and readers, and the
// UAVs by state, after a short wait for discovery and the TRANSIENT_LOCAL statuses.
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "monitor_session.hpp"
#include "skylink/monitor/commands.hpp"

namespace skylink::monitor {

namespace {

void print_text(const std::vector<TopicCensus>& topics, const StateCounts& counts,
                std::size_t uavs) {
  std::cout << fmt::format("{:<30} {:<34} {:>7} {:>7}\n", "topic", "type", "writers", "readers");
  for (const TopicCensus& t : topics) {
    std::cout << fmt::format("{:<30} {:<34} {:>7} {:>7}\n", t.topic, t.type.empty() ? "-" : t.type,
                             t.writers, t.readers);
  }
  std::cout << fmt::format("UAVs {}:", uavs);
  for (const UavState state : kAllUavStates) {
    std::cout << fmt::format(" {} {}", state_name(state), counts[static_cast<std::size_t>(state)]);
  }
  std::cout << '\n';
}

void print_json(const std::vector<TopicCensus>& topics, const StateCounts& counts,
                std::size_t uavs) {
  nlohmann::ordered_json out;
  out["topics"] = nlohmann::ordered_json::array();
  for (const TopicCensus& t : topics) {
    out["topics"].push_back(
        {{"topic", t.topic}, {"type", t.type}, {"writers", t.writers}, {"readers", t.readers}});
  }
  out["uavs"] = uavs;
  nlohmann::ordered_json by_state;
  for (const UavState state : kAllUavStates) {
    by_state[std::string(state_name(state))] = counts[static_cast<std::size_t>(state)];
  }
  out["uavs_by_state"] = by_state;
  std::cout << out.dump() << '\n';
}

}  // namespace

int run_list(const MonitorArgs& common, const ListArgs& args, StopFlag& stop) {
  return guarded([&] {
    FieldErrors errors;
    if (!(std::isfinite(args.wait_s) && args.wait_s >= 0.0 && args.wait_s <= 3600.0)) {
      errors.push_back({"--wait-s", fmt::format("{}", args.wait_s), "[0, 3600] s"});
    }
    MonitorSession session(common, std::move(errors), FleetViewConfig{});
    if (stop.wait_for(std::chrono::duration<double>(args.wait_s))) {
      return kExitSignalBase + stop.signal();
    }
    const std::vector<TopicCensus> topics = session.census().topics();
    const StateCounts counts = session.view().state_counts();
    std::size_t uavs = 0;
    for (const std::size_t n : counts) uavs += n;
    if (args.json) {
      print_json(topics, counts, uavs);
    } else {
      print_text(topics, counts, uavs);
    }
    return kExitOk;
  });
}

}  // namespace skylink::monitor
