#!/usr/bin/env bash
# e2e_hostile_batch_steer: a batch fleet (--delivery batch --batch-id 5) attacked by a peer
# that writes, every 10 ms, a SpeedCommandBatch of batch 5 for the attacked fleet's uav_ids,
# with the first id twice more and an id nobody registered. Its commands are for UAVs another
# participant registered: each is refused for that UAV alone (wrong_writer), the duplicates
# and the unknown id with their own reasons, and the fleet flies exactly as without it
# (hostile_lib.sh). The service's counters show every kind of drop.
#   bash hostile_batch_steer.sh <skylink-netsvc> <skylink-agent> <skylink-hostile-peer>
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=hostile_lib.sh
source "$(dirname "$0")/hostile_lib.sh"
hostile_init hostile_batch_steer 19 "$@"
HOSTILE_AGENT_FLAGS=(--delivery batch --batch-id 5)

# drops <reason>: the service's total of commands dropped for that reason, at its last summary.
drops() {
  e2e_last_summary netsvc | sed -nE "s/.* $1=([0-9]+).*/\\1/p"
}

check_attack() {
  hostile_expect_action batches_sent ge 10
  local summary
  summary=$(e2e_last_summary netsvc)
  echo "service after the attack: $summary"
  (($(drops wrong_writer) >= HOSTILE_FLEET_UAVS)) ||
    e2e_fail "the peer's commands were not dropped as wrong_writer: $summary"
  (($(drops batch_duplicate) >= 2)) || e2e_fail "no batch_duplicate drops: $summary"
  (($(drops unknown) >= 1)) || e2e_fail "no unknown drops: $summary"
  # The fleet's own batches: nothing of them was dropped.
  (($(drops wrong_batch) == 0)) || e2e_fail "wrong_batch drops: $summary"
  (($(drops bad_speed) == 0)) || e2e_fail "bad_speed drops: $summary"
  grep -qE 'command dropped reason=batch_duplicate .*batch=5 ' "$E2E_TMP/netsvc.log" ||
    e2e_fail "the service's log has no batch_duplicate line for batch 5"
  grep -qE 'command dropped reason=wrong_writer ' "$E2E_TMP/netsvc.log" ||
    e2e_fail "the service's log has no wrong_writer line"
}
hostile_case --mode batch-steer --batch-id 5 --first-id $((HOSTILE_FLEET_UAVS + 1)) \
  --count "$HOSTILE_FLEET_UAVS"
