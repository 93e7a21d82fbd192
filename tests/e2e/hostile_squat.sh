#!/usr/bin/env bash
# e2e_hostile_squat: a peer announcing the name "squatter" registers the attacked fleet's own
# uav_ids (21-40) before the fleet does, and keeps them alive. The service allocates uav_ids
# 1-1000 to the identity "skylink-agent" (service.uav_id_owners), the name skylink-agent
# announces by default: every squatting registration is refused REASON_NOT_ALLOCATED (8), and
# the fleet flies exactly as without the peer (hostile_lib.sh). Without the allocation the
# peer holds the ids and the fleet is refused REASON_WRONG_WRITER.
#   bash hostile_squat.sh <skylink-netsvc> <skylink-agent> <skylink-hostile-peer>
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=hostile_lib.sh
source "$(dirname "$0")/hostile_lib.sh"
hostile_init hostile_squat 16 "$@"

squatted=$HOSTILE_FLEET_UAVS
printf 'service:\n  uav_id_owners:\n    skylink-agent: "1-1000"\n' >"$E2E_TMP/service.yaml"
HOSTILE_SERVICE_FLAGS=(--service-config "$E2E_TMP/service.yaml")

check_attack() {
  hostile_expect_action registrations_flooded eq "$squatted"
  hostile_expect_action statuses_rejected_reason_8 ge "$squatted"
  hostile_expect_action statuses_accepted eq 0
}
hostile_case --mode flood --count "$squatted" --first-id $((HOSTILE_FLEET_UAVS + 1)) \
  --name squatter
