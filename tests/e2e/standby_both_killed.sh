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
# shellcheck source-path=SCRIPTDIR source=standby_lib.sh
source "$(dirname "$0")/standby_lib.sh"
e2e_init standby_both_killed 28 "$1" "$2"

standby_fly_mid_flight
kill -KILL "$primary" "$standby"
e2e_expect_exit "$primary" 10 $((128 + 9)) "the killed primary"
e2e_expect_exit "$standby" 10 $((128 + 9)) "the killed standby"
e2e_expect_gone "$primary" "the killed primary"
e2e_expect_gone "$standby" "the killed standby"
standby_expect_none_done "$E2E_TMP/primary.log" "$E2E_TMP/standby.log"
e2e_alive "$agent" || e2e_fail "the agent ended with the services"

# One service again, in the primary's role.
e2e_start_service netsvc-new "${STANDBY_SERVICE_FLAGS[@]}"
new=$E2E_LAST_PID
new_log="$E2E_TMP/netsvc-new.log"

e2e_expect_exit "$agent" 120 0 "the agent"
e2e_check_outputs "$E2E_TMP/agent" 1 50
standby_expect_all_resumed "one restart per UAV"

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
standby_expect_reference

e2e_stop_service "$new" netsvc-new
e2e_expect_totals netsvc-new 100 0 0
# At least one KPI per UAV that the agent had (k >= 1) was not written again.
superseded=$(e2e_last_summary netsvc-new | sed -E 's/.* superseded=([0-9]+).*/\1/')
((superseded >= 50)) ||
  e2e_fail "the new service superseded $superseded KPIs, fewer than 50: $(e2e_last_summary netsvc-new)"
echo "killed both services after segment $STANDBY_K; the new service resumed all 50 flights" \
  "(superseded $superseded KPIs); longest wait for a KPI ${STANDBY_GAP_S} s"
