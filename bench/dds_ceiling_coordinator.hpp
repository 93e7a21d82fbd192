// The coordinator of skylink_dds_ceiling: starts this program again as the service and as
// --procs agent processes, waits until every one has matched its peers, starts the agents at
// once, stops the service when they have ended, and reports (dds_ceiling_report.hpp).
#pragma once

#include "dds_ceiling_options.hpp"

namespace skylink::ceiling {

// An exit code (dds_ceiling_options.hpp). The children's logs and results are in a temporary
// folder, removed after a clean run and kept (and named) after any other.
int run_coordinator(CeilingOptions options);

}  // namespace skylink::ceiling
