#!/usr/bin/env bash
# e2e_service_restart: a service and an agent with 10 UAVs; the service is SIGKILLed while
# the UAVs fly and a new one is started on the same domain. The agent must finish all its
# UAVs (exit 0, 10 summaries), and every flight must go on where it was, as if the service
# had never stopped.
#
# What a UAV experiences (services/netsvc/src/fleet_store.cpp, FleetStore::admit and
# complete_segment, and clients/agent/src/fleet_agent_impl.cpp, restart_flight; docs/dds.md,
# "When the service restarts"):
#   - the killed service answers nothing more: the KPI of the segment in flight never comes;
#   - the new service receives the agent's TRANSIENT_LOCAL registration and its
#     TRANSIENT_LOCAL command history (the agent writes nothing), admits the registration
#     and flies the commands again from segment 0, writing no KPI the agent had already
#     (superseded: the agent's next command was there), and the KPI of the segment in flight;
#   - the agent takes the new acceptance once the old service's status writer is gone
#     ("the flight goes on where it is"), and the KPI it waited for.
# Checked here: the agent resumed every UAV and restarted none; the new service flew each
# UAV from segment 0 and superseded at least one KPI per UAV; each segments.csv equals, byte
# for byte, that of a reference agent flying the same rd_seeds (UAVs 11-20, --seed-base 1)
# without a restart; fleet.json reports 10 resumes and the longest wait for a KPI.
#
# The realtime clock (KPIs published duration_s * time_scale after the command) makes a
# mission last about 5 wall seconds, so the kill lands mid-flight whatever the load.
#   bash service_restart.sh <skylink-netsvc> <skylink-agent>
set -euo pipefail
source "$(dirname "$0")/e2e_lib.sh"
e2e_init service_restart 20 "$1" "$2"

service_flags=(--clock realtime --time-scale 0.02 --summary-period 1 --log-level trace --resume)
e2e_start_service netsvc-old "${service_flags[@]}"
old=$E2E_LAST_PID
old_log="$E2E_TMP/netsvc-old.log"
# --timeout-s: the UAVs hear nothing between the kill and the new service's answer.
e2e_start_agent agent 1-10 --seed-base 1 --timeout-s 90 --keep-commands
agent=$E2E_LAST_PID

# In flight: the old service flew segment 1 of every UAV; none is done (40 segments).
e2e_wait_uavs "$old_log" 1 10 '\] uav=%d seg=1: flown ' 30 "$agent"
kill -KILL "$old"
e2e_expect_exit "$old" 10 $((128 + 9)) "the killed service"
e2e_expect_gone "$old" "the killed service"
if grep -qE '\] uav=([1-9]|10): done$' "$old_log"; then
  e2e_fail "a UAV finished before the kill; the test proves nothing"
fi
e2e_alive "$agent" || e2e_fail "the agent ended with the old service"

e2e_start_service netsvc-new "${service_flags[@]}"
new=$E2E_LAST_PID
new_log="$E2E_TMP/netsvc-new.log"
# The reference: the same 10 rd_seeds flown from the start by another agent process.
e2e_start_agent reference 11-20 --seed-base 1 --timeout-s 60 --keep-commands
reference=$E2E_LAST_PID

e2e_expect_exit "$agent" 120 0 "the agent"
e2e_check_outputs "$E2E_TMP/agent" 1 10
e2e_expect_exit "$reference" 120 0 "the reference agent"
e2e_check_outputs "$E2E_TMP/reference" 11 20

# The new service re-served every registration, and flew each mission again from segment 0.
missing=$(e2e_missing_uavs "$new_log" 1 10 '\] uav=%d: registered segments=40 ')
[[ -z $missing ]] || e2e_fail "the new service did not register uavs $missing"
missing=$(e2e_missing_uavs "$new_log" 1 10 '\] uav=%d: done$')
[[ -z $missing ]] || e2e_fail "the new service did not finish uavs $missing"
for id in $(seq 1 10); do
  first=$(grep -m 1 -E "\] uav=$id seg=[0-9]+: flown " "$new_log" | sed -E 's/.* seg=([0-9]+):.*/\1/')
  [[ $first == 0 ]] || e2e_fail "uav=$id: the new service's first segment is '$first', not 0"
done
# The agent resumed each flight and restarted none.
missing=$(e2e_missing_uavs "$E2E_TMP/agent.log" 1 10 \
  'uav=%d seg=[0-9]+: a new service accepted the registration; the flight goes on where it is')
[[ -z $missing ]] || e2e_fail "the agent did not resume uavs $missing"
if grep -q 'flying the mission again from segment 0' "$E2E_TMP/agent.log"; then
  e2e_fail "the agent restarted a flight from segment 0"
fi
summary=$(grep 'summary: ' "$new_log" | tail -n 1)
superseded=$(sed -E 's/.* superseded=([0-9]+).*/\1/' <<<"$summary")
((superseded >= 10)) || e2e_fail "the new service superseded $superseded KPIs, fewer than 10: $summary"
# (fleet.json is indented, one key per line.)
resumes=$(sed -nE 's/^  "resumes": ([0-9]+),?$/\1/p' "$E2E_TMP/agent/fleet.json")
gap_s=$(grep -A 3 '"longest_kpi_gap"' "$E2E_TMP/agent/fleet.json" | sed -nE 's/^ *"s": ([0-9.e+-]+),?$/\1/p')
[[ $resumes == 10 ]] || e2e_fail "fleet.json: resumes=$resumes, not 10"
awk -v g="$gap_s" 'BEGIN { exit !(g > 0) }' || e2e_fail "fleet.json: longest_kpi_gap.s=$gap_s"
# The resumed flights equal undisturbed ones on the same seeds.
for id in $(seq 1 10); do
  cmp -s "$E2E_TMP/agent/uav-$id/segments.csv" "$E2E_TMP/reference/uav-$((id + 10))/segments.csv" ||
    e2e_fail "uav=$id: segments.csv differs from the undisturbed flight of the same seed (uav=$((id + 10)))"
done

stamp() { grep -m 1 -E -- "$1" "$2" | sed -E 's/^\[([^]]*)\].*/\1/'; }
echo "new service ready at $(stamp 'ready: domain=' "$new_log"), first registration of" \
  "uavs 1-10 re-served at $(stamp '\] uav=([1-9]|10): registered ' "$new_log"), agent" \
  "resumed its first UAV at $(stamp 'the flight goes on where it is' "$E2E_TMP/agent.log");" \
  "longest wait for a KPI ${gap_s} s"

e2e_stop_service "$new" netsvc-new
e2e_expect_totals netsvc-new 20 0 0
