// One LinkKpi as text, for `skylink-monitor echo`: a YAML document (the habit of
// `ros2 topic echo`) or one line of JSON (NDJSON, for any language). Field names are the
// IDL's (idl/skylink/kpi.idl); numbers keep every bit (shortest round-trip form).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "skylink/kpiPubSubTypes.h"

namespace skylink::monitor {

nlohmann::ordered_json kpi_to_json(const msg::LinkKpi& kpi);

// "uav_id: 17\nsegment_index: 3\n...\n---\n"
std::string kpi_to_yaml(const msg::LinkKpi& kpi);

}  // namespace skylink::monitor
