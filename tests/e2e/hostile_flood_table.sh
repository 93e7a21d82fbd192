#!/usr/bin/env bash
# e2e_hostile_flood_table: the flood of hostile_flood.sh, but larger than the DDS tables a
# service sized for its fleet would have: a service of 50 UAVs (service.max_uavs: 50,
# endpoints sized for 100 instances) and a peer keeping 1000 uav_ids registered, 25 of them
# admitted (service.max_uavs_per_participant: 25, above the fleet's 20). The service's
# registration and command readers have no instance bound (skylink_qos.xml), so the flood
# cannot fill them, and the fleet, registered after it, flies exactly as without it
# (hostile_lib.sh). With a bounded reader the fleet's registrations are refused by DDS before
# the service sees them.
#   bash hostile_flood_table.sh <skylink-netsvc> <skylink-agent> <skylink-hostile-peer>
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=hostile_lib.sh
source "$(dirname "$0")/hostile_lib.sh"
hostile_init hostile_flood_table 17 "$@"

flood_uavs=1000
quota=25
printf 'service:\n  max_uavs: 50\n  max_uavs_per_participant: %d\n' "$quota" >"$E2E_TMP/service.yaml"
HOSTILE_SERVICE_FLAGS=(--service-config "$E2E_TMP/service.yaml")

check_attack() {
  hostile_expect_action registrations_flooded eq "$flood_uavs"
  hostile_expect_action statuses_accepted ge 1
  hostile_expect_action uavs_held_max le "$quota"
}
hostile_case --mode flood --count "$flood_uavs" --first-id 100000
