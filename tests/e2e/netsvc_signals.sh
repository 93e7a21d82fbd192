#!/usr/bin/env bash
# skylink-netsvc's stop signals (taken by client::take_stop_signals, as in skylink-agent and
# skylink-stress): SIGTERM and SIGINT each stop it cleanly (deactivate, shutdown, exit 0); a
# second signal while it stops ends it at once with 128 + that signal.
#   bash netsvc_signals.sh <skylink-netsvc> <skylink-agent>
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=e2e_lib.sh
source "$(dirname "$0")/e2e_lib.sh"
e2e_init netsvc_signals 25 "$1" "$2"

for sig in TERM INT; do
  e2e_start_service "netsvc-$sig"
  pid=$E2E_LAST_PID
  kill "-$sig" "$pid"
  e2e_expect_exit "$pid" 30 0 "the service after SIG$sig"
  e2e_wait_log "$E2E_TMP/netsvc-$sig.log" "signal=SIG$sig: stopping" 1
  e2e_wait_log "$E2E_TMP/netsvc-$sig.log" "finalized: DDS entities deleted" 1
done

# A second signal during the stop. The stop must still be under way when it comes, on any
# machine: a frozen agent (SIGSTOP) cannot acknowledge the disposals the stop writes, so the
# service waits its 2 s acknowledgement timeout, and the second signal goes in only once the
# log says the stop began. In real time the UAV is still flying then (one segment lasts tens
# of seconds), so the agent has not ended on its own.
e2e_start_service netsvc-twice --clock realtime --log-level debug
pid=$E2E_LAST_PID
e2e_start_agent agent-twice 1
agent=$E2E_LAST_PID
e2e_wait_log "$E2E_TMP/netsvc-twice.log" "uav=1: registered" 30 "$pid"
kill -STOP "$agent"
kill -TERM "$pid"
e2e_wait_log "$E2E_TMP/netsvc-twice.log" "signal=SIGTERM: stopping" 30 "$pid"
kill -INT "$pid"
e2e_wait_gone "$pid" 30 "the service after two signals"
code=0
wait "$pid" || code=$?
kill -CONT "$agent" 2>/dev/null || true
((code == 128 + 2)) ||
  e2e_fail "after SIGTERM then SIGINT the service exited $code, expected 130 (128 + SIGINT)"
grep -q "finalized: DDS entities deleted" "$E2E_TMP/netsvc-twice.log" &&
  e2e_fail "the service finished its stop although a second signal came during it"
echo "netsvc_signals: two signals: exit $code"
