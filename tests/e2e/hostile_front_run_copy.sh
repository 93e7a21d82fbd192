#!/usr/bin/env bash
# e2e_hostile_front_run_copy: a peer that answers every registration it sees with a copy of it
# from its own DataWriter (same uav_id, same fields), at once and then every 10 ms for the whole
# attack, trying to take the UAV over or to get the service's answers to it mixed up with the
# owner's. The service allocates uav_ids 1-1000 to the identity "skylink-agent"
# (service.uav_id_owners), the name skylink-agent announces by default: every copy is refused
# REASON_NOT_ALLOCATED (8) whichever comes first, and the fleet flies exactly as without the
# peer (hostile_lib.sh lists the checks). Without an allocation the first registration the
# service takes wins: the owner's, unless it was lost on the way and repaired after a copy
# (docs/dds.md, "Threat model").
#   bash hostile_front_run_copy.sh <skylink-netsvc> <skylink-agent> <skylink-hostile-peer>
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=hostile_lib.sh
source "$(dirname "$0")/hostile_lib.sh"
hostile_init hostile_front_run_copy 3 "$@"

printf 'service:\n  uav_id_owners:\n    skylink-agent: "1-1000"\n' >"$E2E_TMP/service.yaml"
HOSTILE_SERVICE_FLAGS=(--service-config "$E2E_TMP/service.yaml")

check_attack() {
  hostile_expect_action registrations_seen ge "$HOSTILE_FLEET_UAVS"
  hostile_expect_action uavs_targeted eq "$HOSTILE_FLEET_UAVS"
  hostile_expect_action registrations_copied ge "$HOSTILE_FLEET_UAVS"
  hostile_expect_action statuses_rejected_reason_8 ge "$HOSTILE_FLEET_UAVS"
  hostile_expect_action statuses_accepted eq 0
}
hostile_case --mode front-run --copy
