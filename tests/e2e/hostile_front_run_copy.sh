#!/usr/bin/env bash
# e2e_hostile_front_run_copy: a peer that answers every registration it sees with a copy of it
# from its own DataWriter (same uav_id, same fields), at once and then every 10 ms for the whole
# attack, trying to take the UAV over or to get the service's answers to it mixed up with the
# owner's. The fleet must fly exactly as without it (hostile_lib.sh lists the checks).
#   bash hostile_front_run_copy.sh <skylink-netsvc> <skylink-agent> <skylink-hostile-peer>
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=hostile_lib.sh
source "$(dirname "$0")/hostile_lib.sh"
hostile_init hostile_front_run_copy 3 "$@"

check_attack() {
  hostile_expect_action registrations_seen ge "$HOSTILE_FLEET_UAVS"
  hostile_expect_action uavs_targeted eq "$HOSTILE_FLEET_UAVS"
  hostile_expect_action registrations_copied ge "$HOSTILE_FLEET_UAVS"
}
hostile_case --mode front-run --copy
