#!/usr/bin/env bash
# e2e_hostile_forge_kpi: a peer that reads the service's LinkKpis and, for each, writes a LinkKpi
# of the same UAV for the next segment (the same figures, segment_index + 1) and one with
# done = true, at once and then every 10 ms: a KPI that arrives before the genuine one would
# feed the agent's learner figures the service never computed, or end its mission early. The
# fleet must fly exactly as without it (hostile_lib.sh).
#   bash hostile_forge_kpi.sh <skylink-netsvc> <skylink-agent> <skylink-hostile-peer>
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=hostile_lib.sh
source "$(dirname "$0")/hostile_lib.sh"
hostile_init hostile_forge_kpi 13 "$@"

check_attack() {
  # The peer saw most KPIs: its reader is volatile and keeps the last 4 of each UAV while its
  # thread forges two KPIs for each one it takes, so it loses some (773 of 800 once under
  # load), and the service's writer can match it a moment after the peer saw the writer. What
  # the attack did is in the forged counts below.
  hostile_expect_action kpis_seen ge $((HOSTILE_FLEET_UAVS * $(e2e_segments) / 2))
  hostile_expect_action uavs_targeted eq "$HOSTILE_FLEET_UAVS"
  hostile_expect_action kpis_forged_next ge "$HOSTILE_FLEET_UAVS"
  hostile_expect_action kpis_forged_done ge "$HOSTILE_FLEET_UAVS"
}
hostile_case --mode forge-kpi
