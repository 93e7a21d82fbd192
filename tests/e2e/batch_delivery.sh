#!/usr/bin/env bash
# e2e_batch_delivery: batched delivery flies every mission bit for bit as the per-UAV topics.
# A lock-step fleet of 20 UAVs flown three times, each against a fresh skylink-netsvc:
#   1. one agent process, --delivery per-uav (the reference);
#   2. one agent process, --delivery batch;
#   3. a mixed fleet: uavs 1-10 per-uav and 11-20 batch, two processes, one service.
# Every UAV's segments.csv is byte-identical to the reference; the batch runs really went
# through the batch topics (the service counts batch samples in and out, the per-UAV run
# none), and no command is dropped.
#   bash batch_delivery.sh <skylink-netsvc> <skylink-agent>
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=e2e_lib.sh
source "$(dirname "$0")/e2e_lib.sh"
e2e_init batch_delivery 0 "$1" "$2"

uavs=20

# fly <run> <agent log>:<uav ids>:<seed base>:<delivery flags>...: one service, the agents,
# all to the end; the service's last summary in $E2E_TMP/<run>.summary.
fly() {
  local run=$1 spec log ids seed flags pids=()
  shift
  e2e_start_service "$run-netsvc" --summary-period 1
  local svc=$E2E_LAST_PID
  for spec in "$@"; do
    IFS=: read -r log ids seed flags <<<"$spec"
    # shellcheck disable=SC2086
    e2e_start_agent "$log" "$ids" --seed-base "$seed" --policy ucb --timeout-s 60 $flags
    pids+=("$E2E_LAST_PID")
  done
  local pid
  for pid in "${pids[@]}"; do e2e_expect_exit "$pid" 120 0 "an agent of run $run"; done
  e2e_stop_service "$svc" "$run-netsvc"
  e2e_expect_totals "$run-netsvc" "$uavs" 0 0
  e2e_last_summary "$run-netsvc" >"$E2E_TMP/$run.summary"
  grep -qE "$E2E_NO_DROPS" "$E2E_TMP/$run.summary" ||
    e2e_fail "run $run dropped commands: $(cat "$E2E_TMP/$run.summary")"
}

# same_segments <reference dir> <dir> <first> <last>
same_segments() {
  local id
  for ((id = $3; id <= $4; ++id)); do
    cmp -s "$1/uav-$id/segments.csv" "$2/uav-$id/segments.csv" ||
      e2e_fail "uav $id: $2/uav-$id/segments.csv differs from the per-UAV run's"
  done
}

fly perUav "perUav:1-$uavs:1:--delivery per-uav"
e2e_check_outputs "$E2E_TMP/perUav" 1 "$uavs"
grep -q ' batches in=0 out=0 ' "$E2E_TMP/perUav.summary" ||
  e2e_fail "the per-UAV run used batch samples: $(cat "$E2E_TMP/perUav.summary")"

fly batch "batch:1-$uavs:1:--delivery batch --batch-id 7"
e2e_check_outputs "$E2E_TMP/batch" 1 "$uavs"
same_segments "$E2E_TMP/perUav" "$E2E_TMP/batch" 1 "$uavs"
grep -qE ' batches in=[1-9][0-9]* out=[1-9][0-9]* ' "$E2E_TMP/batch.summary" ||
  e2e_fail "the batch run wrote no batch samples: $(cat "$E2E_TMP/batch.summary")"

# The batch process takes the default batch_id (its pid).
fly mixed "mixedA:1-10:1:--delivery per-uav" "mixedB:11-$uavs:11:--delivery batch"
e2e_check_outputs "$E2E_TMP/mixedA" 1 10
e2e_check_outputs "$E2E_TMP/mixedB" 11 "$uavs"
same_segments "$E2E_TMP/perUav" "$E2E_TMP/mixedA" 1 10
same_segments "$E2E_TMP/perUav" "$E2E_TMP/mixedB" 11 "$uavs"
grep -qE ' batches in=[1-9][0-9]* out=[1-9][0-9]* ' "$E2E_TMP/mixed.summary" ||
  e2e_fail "the mixed run wrote no batch samples: $(cat "$E2E_TMP/mixed.summary")"
grep -qE 'batched delivery, batch_id=[1-9][0-9]*' "$E2E_TMP/mixedB.log" ||
  e2e_fail "the batch agent of the mixed run does not log its batch_id"
for log in perUav-netsvc batch-netsvc mixed-netsvc; do
  if grep -E '\] \[(error|critical)\]' "$E2E_TMP/$log.log"; then e2e_fail "$log logged errors"; fi
done
