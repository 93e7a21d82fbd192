#!/usr/bin/env bash
# e2e_standby_takeover: a primary and a standby (skylink-netsvc --standby) serve one shard; an
# agent flies 50 UAVs. The primary is SIGKILLed at a random segment. The standby, which
# followed every registration and command without writing, takes every flight over where it
# is (docs/dds.md, "Hot standby"): the agent finishes all 50 UAVs, each resumed once, and each
# segments.csv equals, byte for byte, an undisturbed flight of the same rd_seed (UAVs 51-100,
# flown afterwards by a reference agent). fleet.json reports the longest wait for a KPI.
# Then the primary is started again while the standby speaks: it stays unheard, the fleet
# goes on with the standby, and the reference agent's flights equal the first ones.
#
# The realtime clock (KPIs published duration_s * time_scale after the command) makes a
# mission last about 5 wall seconds, so the kill lands mid-flight whatever the load.
#   bash standby_takeover.sh <skylink-netsvc> <skylink-agent>
set -euo pipefail
source "$(dirname "$0")/e2e_lib.sh"
e2e_init standby_takeover 23 "$1" "$2"

service_flags=(--clock realtime --time-scale 0.02 --summary-period 1 --log-level trace --resume)
e2e_start_service primary "${service_flags[@]}"
primary=$E2E_LAST_PID
e2e_start_service standby "${service_flags[@]}" --standby
standby=$E2E_LAST_PID
grep -q 'standby: following shard' "$E2E_TMP/standby.log" || e2e_fail "the standby did not say so"

e2e_start_agent agent 1-50 --seed-base 1 --timeout-s 90 --keep-commands
agent=$E2E_LAST_PID
# The kill: once every UAV flew segment k, a random one of 1-4.
k=$((1 + RANDOM % 4))
e2e_wait_uavs "$E2E_TMP/primary.log" 1 50 "\\] uav=%d seg=$k: flown " 60 "$agent"
# The standby flew the same segments, silently.
e2e_wait_uavs "$E2E_TMP/standby.log" 1 50 "\\] uav=%d seg=$k: flown " 10 "$agent"
if grep -q 'takeover:' "$E2E_TMP/standby.log"; then
  e2e_fail "the standby took over while the primary was alive"
fi
kill -KILL "$primary"
e2e_expect_exit "$primary" 10 $((128 + 9)) "the killed primary"
if grep -qE '\] uav=([1-9]|[1-4][0-9]|50): done$' "$E2E_TMP/primary.log"; then
  e2e_fail "a UAV finished before the kill; the test proves nothing"
fi
e2e_wait_log "$E2E_TMP/standby.log" 'takeover: no other service speaks for shard' 30 "$standby"

# The primary again, while the standby speaks.
e2e_start_service primary-again "${service_flags[@]}"
primary_again=$E2E_LAST_PID

e2e_expect_exit "$agent" 120 0 "the agent"
e2e_check_outputs "$E2E_TMP/agent" 1 50
missing=$(e2e_missing_uavs "$E2E_TMP/agent.log" 1 50 \
  'uav=%d seg=[0-9]+: a new service accepted the registration; the flight goes on where it is')
[[ -z $missing ]] || e2e_fail "the agent did not resume uavs $missing"
if grep -q 'flying the mission again from segment 0' "$E2E_TMP/agent.log"; then
  e2e_fail "the agent restarted a flight from segment 0"
fi
resumes=$(sed -nE 's/^  "resumes": ([0-9]+),?$/\1/p' "$E2E_TMP/agent/fleet.json")
[[ $resumes == 50 ]] || e2e_fail "fleet.json: resumes=$resumes, not 50 (one takeover per UAV)"
gap_s=$(grep -A 3 '"longest_kpi_gap"' "$E2E_TMP/agent/fleet.json" |
  sed -nE 's/^ *"s": ([0-9.e+-]+),?$/\1/p')
awk -v g="$gap_s" 'BEGIN { exit !(g > 0) }' || e2e_fail "fleet.json: longest_kpi_gap.s=$gap_s"

# The reference: the same 50 rd_seeds, undisturbed (the standby and the primary both run).
e2e_start_agent reference 51-100 --seed-base 1 --timeout-s 60 --keep-commands
reference=$E2E_LAST_PID
e2e_expect_exit "$reference" 120 0 "the reference agent"
e2e_check_outputs "$E2E_TMP/reference" 51 100
for id in $(seq 1 50); do
  cmp -s "$E2E_TMP/agent/uav-$id/segments.csv" "$E2E_TMP/reference/uav-$((id + 50))/segments.csv" ||
    e2e_fail "uav=$id: segments.csv differs from the undisturbed flight (uav=$((id + 50)))"
done
echo "killed the primary after segment $k; longest wait for a KPI ${gap_s} s;" \
  "$(grep -m 1 'takeover:' "$E2E_TMP/standby.log" | sed -E 's/.*takeover: //')"

e2e_stop_service "$primary_again" primary-again
e2e_stop_service "$standby" standby
