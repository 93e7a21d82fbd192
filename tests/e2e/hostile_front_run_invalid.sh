#!/usr/bin/env bash
# e2e_hostile_front_run_invalid: a peer that answers every registration it sees with one of its
# own for the same uav_id with an invalid field (altitude_m = 1), at once and then every 10 ms,
# so that the service keeps rejecting registrations of the fleet's uav_ids. The fleet must fly
# exactly as without it (hostile_lib.sh lists the checks).
#   bash hostile_front_run_invalid.sh <skylink-netsvc> <skylink-agent> <skylink-hostile-peer>
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=hostile_lib.sh
source "$(dirname "$0")/hostile_lib.sh"
hostile_init hostile_front_run_invalid 5 "$@"

check_attack() {
  hostile_expect_action registrations_seen ge "$HOSTILE_FLEET_UAVS"
  hostile_expect_action uavs_targeted eq "$HOSTILE_FLEET_UAVS"
  hostile_expect_action registrations_invalid ge "$HOSTILE_FLEET_UAVS"
}
hostile_case --mode front-run
