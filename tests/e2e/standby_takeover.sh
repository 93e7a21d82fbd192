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
# shellcheck source-path=SCRIPTDIR source=standby_lib.sh
source "$(dirname "$0")/standby_lib.sh"
e2e_init standby_takeover 23 "$1" "$2"

standby_fly_mid_flight
kill -KILL "$primary"
e2e_expect_exit "$primary" 10 $((128 + 9)) "the killed primary"
standby_expect_none_done "$E2E_TMP/primary.log"
e2e_wait_log "$E2E_TMP/standby.log" 'takeover: no other service speaks for shard' 30 "$standby"

# The primary again, while the standby speaks.
e2e_start_service primary-again "${STANDBY_SERVICE_FLAGS[@]}"
primary_again=$E2E_LAST_PID

e2e_expect_exit "$agent" 120 0 "the agent"
e2e_check_outputs "$E2E_TMP/agent" 1 50
standby_expect_all_resumed "one takeover per UAV"

# The reference: the same 50 rd_seeds, undisturbed (the standby and the primary both run).
standby_expect_reference
echo "killed the primary after segment $STANDBY_K; longest wait for a KPI ${STANDBY_GAP_S} s;" \
  "$(grep -m 1 'takeover:' "$E2E_TMP/standby.log" | sed -E 's/.*takeover: //')"

e2e_stop_service "$primary_again" primary-again
e2e_stop_service "$standby" standby
