#!/usr/bin/env bash
# e2e_standby_both_killed: a primary and a standby (skylink-netsvc --standby) serve one shard;
# an agent flies 50 UAVs. Both services are SIGKILLed at a random segment, then one service
# is started again, as a primary with --resume. Every flight resumes where it is, from the
# agent's kept registration and command history (docs/dds.md, "When the service restarts"):
# the agent exits 0 with all 50 outputs, resumes each UAV exactly once (fleet.json resumes
# 50) and restarts none ("flying the mission again from segment 0" never appears); the new
# service registers and finishes every UAV, flying each history again from segment 0; and
# each segments.csv equals, byte for byte, an undisturbed flight of the same rd_seed (UAVs
# 51-100, flown afterwards by a reference agent).
#
# What is deterministic here: a flight's registration and the commands given so far fix its
# state, so the segments.csv of each UAV (what the agent received: every KPI, and the speed it
# chose from them), the number of resumes (one per UAV: the agent takes the new acceptance
# once the killed primary's status writer is unmatched, and the standby never had one) and
# the new service's first segment of each UAV (0) do not depend on when the kill lands.
# What is not: the segment each UAV is at when the services die and when the new one answers
# (the realtime clock runs on: k, the kill's segment, is only a lower bound), the number of
# KPIs the new service supersedes and the longest wait for a KPI (about the 5 s participant
# lease), so they are only bounded below.
#
# The flags are those of e2e_standby_takeover: the realtime clock (KPIs published
# duration_s * time_scale after the command) makes a mission last about 5 wall seconds, so
# the kill lands mid-flight whatever the load.
#   bash standby_both_killed.sh <skylink-netsvc> <skylink-agent>
set -euo pipefail
source "$(dirname "$0")/e2e_lib.sh"
e2e_init standby_both_killed 28 "$1" "$2"

service_flags=(--clock realtime --time-scale 0.02 --summary-period 1 --log-level trace --resume)
e2e_start_service primary "${service_flags[@]}"
primary=$E2E_LAST_PID
e2e_start_service standby "${service_flags[@]}" --standby
standby=$E2E_LAST_PID
grep -q 'standby: following shard' "$E2E_TMP/standby.log" || e2e_fail "the standby did not say so"

# --timeout-s: the UAVs hear nothing between the kill and the new service's answer.
e2e_start_agent agent 1-50 --seed-base 1 --timeout-s 90 --keep-commands
agent=$E2E_LAST_PID
# The kill: once every UAV flew segment k, a random one of 1-4, on both services.
k=$((1 + RANDOM % 4))
e2e_wait_uavs "$E2E_TMP/primary.log" 1 50 "\\] uav=%d seg=$k: flown " 60 "$agent"
e2e_wait_uavs "$E2E_TMP/standby.log" 1 50 "\\] uav=%d seg=$k: flown " 10 "$agent"
if grep -q 'takeover:' "$E2E_TMP/standby.log"; then
  e2e_fail "the standby took over while the primary was alive"
fi
kill -KILL "$primary" "$standby"
e2e_expect_exit "$primary" 10 $((128 + 9)) "the killed primary"
e2e_expect_exit "$standby" 10 $((128 + 9)) "the killed standby"
e2e_expect_gone "$primary" "the killed primary"
e2e_expect_gone "$standby" "the killed standby"
if grep -qE '\] uav=([1-9]|[1-4][0-9]|50): done$' "$E2E_TMP/primary.log" "$E2E_TMP/standby.log"; then
  e2e_fail "a UAV finished before the kill; the test proves nothing"
fi
e2e_alive "$agent" || e2e_fail "the agent ended with the services"

# One service again, in the primary's role.
e2e_start_service netsvc-new "${service_flags[@]}"
new=$E2E_LAST_PID
new_log="$E2E_TMP/netsvc-new.log"

e2e_expect_exit "$agent" 120 0 "the agent"
e2e_check_outputs "$E2E_TMP/agent" 1 50
missing=$(e2e_missing_uavs "$E2E_TMP/agent.log" 1 50 \
  'uav=%d seg=[0-9]+: a new service accepted the registration; the flight goes on where it is')
[[ -z $missing ]] || e2e_fail "the agent did not resume uavs $missing"
if grep -q 'flying the mission again from segment 0' "$E2E_TMP/agent.log"; then
  e2e_fail "the agent restarted a flight from segment 0"
fi
resumes=$(sed -nE 's/^  "resumes": ([0-9]+),?$/\1/p' "$E2E_TMP/agent/fleet.json")
[[ $resumes == 50 ]] || e2e_fail "fleet.json: resumes=$resumes, not 50 (one restart per UAV)"
gap_s=$(grep -A 3 '"longest_kpi_gap"' "$E2E_TMP/agent/fleet.json" |
  sed -nE 's/^ *"s": ([0-9.e+-]+),?$/\1/p')
awk -v g="$gap_s" 'BEGIN { exit !(g > 0) }' || e2e_fail "fleet.json: longest_kpi_gap.s=$gap_s"

# The new service re-served every registration and flew each history again from segment 0.
missing=$(e2e_missing_uavs "$new_log" 1 50 '\] uav=%d: registered segments=40 ')
[[ -z $missing ]] || e2e_fail "the new service did not register uavs $missing"
missing=$(e2e_missing_uavs "$new_log" 1 50 '\] uav=%d: done$')
[[ -z $missing ]] || e2e_fail "the new service did not finish uavs $missing"
for id in $(seq 1 50); do
  first=$(grep -m 1 -E "\] uav=$id seg=[0-9]+: flown " "$new_log" | sed -E 's/.* seg=([0-9]+):.*/\1/')
  [[ $first == 0 ]] || e2e_fail "uav=$id: the new service's first segment is '$first', not 0"
done

# The reference: the same 50 rd_seeds, undisturbed (the new service alone).
e2e_start_agent reference 51-100 --seed-base 1 --timeout-s 60 --keep-commands
reference=$E2E_LAST_PID
e2e_expect_exit "$reference" 120 0 "the reference agent"
e2e_check_outputs "$E2E_TMP/reference" 51 100
for id in $(seq 1 50); do
  cmp -s "$E2E_TMP/agent/uav-$id/segments.csv" "$E2E_TMP/reference/uav-$((id + 50))/segments.csv" ||
    e2e_fail "uav=$id: segments.csv differs from the undisturbed flight (uav=$((id + 50)))"
done

e2e_stop_service "$new" netsvc-new
e2e_expect_totals netsvc-new 100 0 0
# At least one KPI per UAV that the agent had (k >= 1) was not written again.
superseded=$(e2e_last_summary netsvc-new | sed -E 's/.* superseded=([0-9]+).*/\1/')
((superseded >= 50)) ||
  e2e_fail "the new service superseded $superseded KPIs, fewer than 50: $(e2e_last_summary netsvc-new)"
echo "killed both services after segment $k; the new service resumed all 50 flights" \
  "(superseded $superseded KPIs); longest wait for a KPI ${gap_s} s"
