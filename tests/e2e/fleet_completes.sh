#!/usr/bin/env bash
# e2e_fleet_completes: skylink-netsvc and one skylink-agent process with 50 UAVs, run to the
# end. The agent exits 0 and writes every UAV's summary; the service counts 50 missions done,
# none expired or failed, drops no command and stops cleanly on SIGTERM.
#   bash fleet_completes.sh <skylink-netsvc> <skylink-agent>
set -euo pipefail
source "$(dirname "$0")/e2e_lib.sh"
e2e_init fleet_completes 0 "$1" "$2"

uavs=50
e2e_start_service netsvc --summary-period 1
svc=$E2E_LAST_PID
e2e_start_agent agent "1-$uavs" --seed-base 1 --policy ucb --timeout-s 60
e2e_expect_exit "$E2E_LAST_PID" 120 0 "the agent"
e2e_check_outputs "$E2E_TMP/agent" 1 "$uavs"
grep -qE "uavs=1-$uavs policy=ucb: done=$uavs failed=0;" "$E2E_TMP/agent.log" ||
  e2e_fail "the agent's log does not report done=$uavs failed=0"

e2e_alive "$svc" || e2e_fail "the service died while the agent flew"
e2e_stop_service "$svc" netsvc
e2e_expect_totals netsvc "$uavs" 0 0
e2e_last_summary netsvc | grep -qE "$E2E_NO_DROPS" ||
  e2e_fail "the service dropped commands: $(e2e_last_summary netsvc)"
if grep -E '\] \[(error|critical)\]' "$E2E_TMP/netsvc.log"; then
  e2e_fail "the service logged errors"
fi
