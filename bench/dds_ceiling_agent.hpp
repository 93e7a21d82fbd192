// The agent role of skylink_dds_ceiling: skylink-agent's two hot endpoints and nothing else.
// A link_kpi reader through a ContentFilteredTopic with the uav_id filter class over the
// process's own range (as FleetAgent::Impl builds it), a speed_command writer with the agent's
// publication-matched listener, and every command written by one sender thread, as
// CommandOutbox does: the KPI listener only takes samples (take_all) and queues the next
// command. Lock-step with no learning: each KPI of a UAV is answered with the command of its
// next segment until the KPI marked done.
//
// Checks per UAV: every KPI exactly once, in segment order. Measures: loop latency (command
// queued for writing -> its KPI taken, where skylink-stress's agents measure it), the time of
// the first command and of the last KPI, and CPU from the start to the last KPI.
#pragma once

#include "dds_ceiling_options.hpp"

namespace skylink::ceiling {

// Matches the service, leaves its ready mark, waits for the start signal, flies every UAV of
// agent_span(options, options.index) and writes its result. An exit code
// (dds_ceiling_options.hpp): kExitLost if a UAV missed, repeated or reordered a KPI.
int run_agent(const CeilingOptions& options);

}  // namespace skylink::ceiling
