#!/usr/bin/env bash
# e2e_standby_killed: a primary and a standby (skylink-netsvc --standby) serve one shard; an
# agent flies 50 UAVs. The *standby* is SIGKILLed at a random segment. Nothing changes for
# the UAVs, which never heard it (docs/dds.md, "Hot standby"): the agent exits 0 with all 50
# outputs, takes no new acceptance and resumes no flight (no "a new service accepted the
# registration", no "is gone; taking the acceptance", fleet.json resumes 0), and each
# segments.csv equals, byte for byte, an undisturbed flight of the same rd_seed (UAVs 51-100,
# flown afterwards by a reference agent). The primary logs no error, drops no command and
# counts the 100 missions done.
#
# The flags are those of e2e_standby_takeover: the realtime clock (KPIs published
# duration_s * time_scale after the command) makes a mission last about 5 wall seconds, so
# the kill lands mid-flight whatever the load; both services resume, the agents keep their
# commands.
#   bash standby_killed.sh <skylink-netsvc> <skylink-agent>
set -euo pipefail
source "$(dirname "$0")/e2e_lib.sh"
e2e_init standby_killed 26 "$1" "$2"

service_flags=(--clock realtime --time-scale 0.02 --summary-period 1 --log-level trace --resume)
e2e_start_service primary "${service_flags[@]}"
primary=$E2E_LAST_PID
e2e_start_service standby "${service_flags[@]}" --standby
standby=$E2E_LAST_PID
grep -q 'standby: following shard' "$E2E_TMP/standby.log" || e2e_fail "the standby did not say so"

e2e_start_agent agent 1-50 --seed-base 1 --timeout-s 90 --keep-commands
agent=$E2E_LAST_PID
# The kill: once every UAV flew segment k, a random one of 1-4, on both services.
k=$((1 + RANDOM % 4))
e2e_wait_uavs "$E2E_TMP/primary.log" 1 50 "\\] uav=%d seg=$k: flown " 60 "$agent"
e2e_wait_uavs "$E2E_TMP/standby.log" 1 50 "\\] uav=%d seg=$k: flown " 10 "$agent"
if grep -q 'takeover:' "$E2E_TMP/standby.log"; then
  e2e_fail "the standby took over while the primary was alive"
fi
kill -KILL "$standby"
e2e_expect_exit "$standby" 10 $((128 + 9)) "the killed standby"
e2e_expect_gone "$standby" "the killed standby"
if grep -qE '\] uav=([1-9]|[1-4][0-9]|50): done$' "$E2E_TMP/primary.log"; then
  e2e_fail "a UAV finished before the kill; the test proves nothing"
fi

e2e_expect_exit "$agent" 120 0 "the agent"
e2e_check_outputs "$E2E_TMP/agent" 1 50
# The UAVs never changed service: no takeover, no resume, no restart.
if grep -m 3 -E 'a new service accepted the registration|is gone; taking the acceptance' \
  "$E2E_TMP/agent.log"; then
  e2e_fail "the agent took another service's acceptance (above) after the standby was killed"
fi
if grep -q 'flying the mission again from segment 0' "$E2E_TMP/agent.log"; then
  e2e_fail "the agent restarted a flight from segment 0"
fi
resumes=$(sed -nE 's/^  "resumes": ([0-9]+),?$/\1/p' "$E2E_TMP/agent/fleet.json")
[[ $resumes == 0 ]] || e2e_fail "fleet.json: resumes=$resumes, not 0 (the primary never went)"
e2e_alive "$primary" || e2e_fail "the primary ended while the agent flew"

# The reference: the same 50 rd_seeds, undisturbed (the primary alone).
e2e_start_agent reference 51-100 --seed-base 1 --timeout-s 60 --keep-commands
reference=$E2E_LAST_PID
e2e_expect_exit "$reference" 120 0 "the reference agent"
e2e_check_outputs "$E2E_TMP/reference" 51 100
for id in $(seq 1 50); do
  cmp -s "$E2E_TMP/agent/uav-$id/segments.csv" "$E2E_TMP/reference/uav-$((id + 50))/segments.csv" ||
    e2e_fail "uav=$id: segments.csv differs from the undisturbed flight (uav=$((id + 50)))"
done

e2e_stop_service "$primary" primary
e2e_expect_totals primary 100 0 0
e2e_last_summary primary | grep -qE "$E2E_NO_DROPS" ||
  e2e_fail "the primary dropped commands: $(e2e_last_summary primary)"
if grep -E '\] \[(error|critical)\]' "$E2E_TMP/primary.log"; then
  e2e_fail "the primary logged errors (above)"
fi
echo "killed the standby after segment $k; the primary flew all 100 missions, none resumed"
