#!/usr/bin/env bash
# e2e_hostile_flood: a peer that registers 2000 plausible UAVs (ids 100000-101999, outside the
# fleet's) from one participant and keeps them alive, against a service that takes at most 100
# live UAVs per participant (service.max_uavs_per_participant). The service holds at most 100
# of them at once (the peer counts the acceptances it gets), and the fleet must fly exactly
# as without the flood (hostile_lib.sh).
#   bash hostile_flood.sh <skylink-netsvc> <skylink-agent> <skylink-hostile-peer>
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=hostile_lib.sh
source "$(dirname "$0")/hostile_lib.sh"
hostile_init hostile_flood 15 "$@"

flood_uavs=2000
quota=100
printf 'service:\n  max_uavs_per_participant: %d\n' "$quota" >"$E2E_TMP/service.yaml"
HOSTILE_SERVICE_FLAGS=(--service-config "$E2E_TMP/service.yaml")

check_attack() {
  hostile_expect_action registrations_flooded eq "$flood_uavs"
  hostile_expect_action statuses_accepted ge 1
  hostile_expect_action uavs_held_max le "$quota"
}
hostile_case --mode flood --count "$flood_uavs" --first-id 100000
