#!/usr/bin/env bash
# e2e_agent_sigkill: one service, two agent processes (UAVs 1-10 and 11-20). The first agent
# is SIGKILLed while its UAVs fly. The second must not notice: it exits 0 with all 10
# summaries. The service expires exactly the 10 orphaned UAVs after its short command
# deadline, keeps serving, and stops cleanly on SIGTERM.
#
# The service runs the realtime clock (a KPI is published duration_s * time_scale after its
# command), so that a mission lasts a few wall seconds, about 5 s here, whatever the load:
# long enough to kill the agent mid-flight, short enough for the test. The worker's trace
# lines ("uav=N seg=K: flown ...") tell when each UAV is in the air.
#   bash agent_sigkill.sh <skylink-netsvc> <skylink-agent>
set -euo pipefail
source "$(dirname "$0")/e2e_lib.sh"
e2e_init agent_sigkill 10 "$1" "$2"

deadline_s=2  # service.command_deadline_s: silence that expires a UAV
e2e_start_service netsvc --clock realtime --time-scale 0.02 --command-deadline "$deadline_s" \
  --summary-period 1 --log-level trace
svc=$E2E_LAST_PID
svc_log="$E2E_TMP/netsvc.log"
e2e_start_agent victim 1-10 --seed-base 1 --timeout-s 60
victim=$E2E_LAST_PID
e2e_start_agent survivor 11-20 --seed-base 1 --timeout-s 60
survivor=$E2E_LAST_PID

# In flight: the service flew segment 1 of every UAV of the victim (segment 0 was commanded,
# its KPI taken and answered). Nothing of the victim is done yet: a mission is ~40 segments.
e2e_wait_uavs "$svc_log" 1 10 '\] uav=%d seg=1: flown ' 30 "$victim"
e2e_alive "$victim" || e2e_fail "the victim agent ended before it was killed"
kill -KILL "$victim"
e2e_expect_exit "$victim" 10 $((128 + 9)) "the killed agent"
e2e_expect_gone "$victim" "the killed agent"
if grep -qE '\] uav=([1-9]|10): done$' "$svc_log"; then
  e2e_fail "a UAV of the victim finished before the kill; the test proves nothing"
fi

e2e_expect_exit "$survivor" 120 0 "the surviving agent"
e2e_check_outputs "$E2E_TMP/survivor" 11 20

# Every UAV of the victim expires (REASON_EXPIRED, logged at info), none of the survivor's.
e2e_wait_uavs "$svc_log" 1 10 '\] uav=%d seg=[0-9]+: expired after ' $((deadline_s + 20)) "$svc"
if grep -E '\] uav=(1[1-9]|20) seg=[0-9]+: expired after ' "$svc_log"; then
  e2e_fail "a UAV of the surviving agent expired"
fi
expired=$(grep -cE '\] uav=[0-9]+ seg=[0-9]+: expired after ' "$svc_log" || true)
((expired == 10)) || e2e_fail "the service expired $expired UAVs, expected 10"

e2e_alive "$svc" || e2e_fail "the service died after the agent was killed"
e2e_stop_service "$svc" netsvc
e2e_expect_totals netsvc 10 10 0
