#!/usr/bin/env bash
# e2e_hostile_forge_status: a peer that, for every registration it sees, writes
# RegistrationStatus samples keyed by that uav_id and that registration's writer GUID, as if it
# were the service: a REASON_EXPIRED rejection and an acceptance with a plausible echo, at once
# and then every 10 ms. The fleet must fly exactly as without it (hostile_lib.sh).
#   bash hostile_forge_status.sh <skylink-netsvc> <skylink-agent> <skylink-hostile-peer>
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=hostile_lib.sh
source "$(dirname "$0")/hostile_lib.sh"
hostile_init hostile_forge_status 7 "$@"

check_attack() {
  hostile_expect_action registrations_seen ge "$HOSTILE_FLEET_UAVS"
  hostile_expect_action uavs_targeted eq "$HOSTILE_FLEET_UAVS"
  hostile_expect_action statuses_forged_expired ge "$HOSTILE_FLEET_UAVS"
  hostile_expect_action statuses_forged_accepted ge "$HOSTILE_FLEET_UAVS"
}
hostile_case --mode forge-status
