#!/usr/bin/env bash
# e2e_service_restart: a service and an agent with 10 UAVs; the service is SIGKILLed while
# the UAVs fly and a new one is started on the same domain. The agent must finish all its
# UAVs (exit 0, 10 summaries), served by the new service.
#
# What a UAV experiences (services/netsvc/src/fleet_store.cpp, FleetStore::admit, and
# clients/agent/src/uav_agent.cpp, UavAgent::restart; docs/dds.md, "What a UAV experiences
# when the service restarts"):
#   - the killed service answers nothing more: the command of the segment in flight is lost;
#   - the new service takes the agent's TRANSIENT_LOCAL registration again (the agent writes
#     nothing) and admits it as a new mission: a fresh Record whose next_segment is 0, a
#     fresh Mission on the same trajectory (same rd_seed), entered at v_min; it answers with a
#     new accepted status and drops any command but segment 0's;
#   - the agent takes that newer acceptance as a restart ("flying the mission again from
#     segment 0"), throws away the segments flown so far and starts a fresh policy.
#   So the mission restarts at segment 0 and the agent's outputs hold the new flight only.
# Checked here: the new service's first flown segment of each UAV is 0; each segments.csv
# has segments 0..39 once; and each restarted UAV's segments.csv equals, byte for byte, that
# of a reference agent flying the same rd_seeds (UAVs 11-20, --seed-base 1) from the start on
# the new service: the restarted flight is a whole new mission, nothing carried over.
#
# The realtime clock (KPIs published duration_s * time_scale after the command) makes a
# mission last about 5 wall seconds, so the kill lands mid-flight whatever the load.
#   bash service_restart.sh <skylink-netsvc> <skylink-agent>
set -euo pipefail
source "$(dirname "$0")/e2e_lib.sh"
e2e_init service_restart 20 "$1" "$2"

service_flags=(--clock realtime --time-scale 0.02 --summary-period 1 --log-level trace)
e2e_start_service netsvc-old "${service_flags[@]}"
old=$E2E_LAST_PID
old_log="$E2E_TMP/netsvc-old.log"
# --timeout-s: the UAVs hear nothing between the kill and the new service's answer.
e2e_start_agent agent 1-10 --seed-base 1 --timeout-s 90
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
e2e_start_agent reference 11-20 --seed-base 1 --timeout-s 60
reference=$E2E_LAST_PID

e2e_expect_exit "$agent" 120 0 "the agent"
e2e_check_outputs "$E2E_TMP/agent" 1 10
e2e_expect_exit "$reference" 120 0 "the reference agent"
e2e_check_outputs "$E2E_TMP/reference" 11 20

# The new service re-served every registration, and flew each mission from segment 0.
missing=$(e2e_missing_uavs "$new_log" 1 10 '\] uav=%d: registered segments=40 ')
[[ -z $missing ]] || e2e_fail "the new service did not register uavs $missing"
missing=$(e2e_missing_uavs "$new_log" 1 10 '\] uav=%d: done$')
[[ -z $missing ]] || e2e_fail "the new service did not finish uavs $missing"
for id in $(seq 1 10); do
  first=$(grep -m 1 -E "\] uav=$id seg=[0-9]+: flown " "$new_log" | sed -E 's/.* seg=([0-9]+):.*/\1/')
  [[ $first == 0 ]] || e2e_fail "uav=$id: the new service's first segment is '$first', not 0"
done
# The agent saw each restart.
missing=$(e2e_missing_uavs "$E2E_TMP/agent.log" 1 10 \
  'uav=%d seg=[0-9]+: the service accepted the registration again .* from segment 0')
[[ -z $missing ]] || e2e_fail "the agent did not restart uavs $missing"
# The restarted flights equal fresh ones on the same seeds.
for id in $(seq 1 10); do
  cmp -s "$E2E_TMP/agent/uav-$id/segments.csv" "$E2E_TMP/reference/uav-$((id + 10))/segments.csv" ||
    e2e_fail "uav=$id: segments.csv differs from the fresh flight of the same seed (uav=$((id + 10)))"
done

stamp() { grep -m 1 -E -- "$1" "$2" | sed -E 's/^\[([^]]*)\].*/\1/'; }
echo "new service ready at $(stamp 'ready: domain=' "$new_log"), first registration of" \
  "uavs 1-10 re-served at $(stamp '\] uav=([1-9]|10): registered ' "$new_log"), agent" \
  "restarted its first UAV at $(stamp 'accepted the registration again' "$E2E_TMP/agent.log")"

e2e_stop_service "$new" netsvc-new
e2e_expect_totals netsvc-new 20 0 0
