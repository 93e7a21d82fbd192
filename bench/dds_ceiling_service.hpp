// The service role of skylink_dds_ceiling: skylink-netsvc's two hot endpoints and nothing else.
// A speed_command reader with the service's profile, mask and listener (take_all, as
// SampleListener does), and a link_kpi writer with its profile and publication-matched
// listener, on a participant sized as skylink-netsvc sizes its own (fleet_size = 2 x the UAVs,
// as skylink-stress starts it with --max-uavs = --uavs). Each command is answered with the
// LinkKpi of that UAV and segment: from the listener (the ceiling: no thread hand-off), or with
// --service-thread through a queue to one worker thread, as skylink-netsvc hands a segment
// to its workers.
#pragma once

#include "dds_ceiling_options.hpp"

namespace skylink::ceiling {

// Matches every agent, leaves its ready mark, answers until the stop signal, then writes its
// result (commands taken, KPIs written, CPU). An exit code (dds_ceiling_options.hpp).
int run_service(const CeilingOptions& options);

}  // namespace skylink::ceiling
