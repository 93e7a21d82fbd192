#!/usr/bin/env bash
# e2e_security_monitor: skylink-monitor in a secured fleet, with the monitor identity of
# scripts/make-pki.sh (read every skylink/* topic, write none). A secured service and agent
# fly 5 UAVs; a secured `skylink-monitor top` that ran through the flight shows all 5 done and
# says security is on as "monitor". An unsecured monitor on the same domain sees no UAV.
#   bash security_monitor.sh <skylink-netsvc> <skylink-agent> <skylink-monitor>
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=e2e_lib.sh
source "$(dirname "$0")/e2e_lib.sh"
# shellcheck source-path=SCRIPTDIR source=security_lib.sh
source "$(dirname "$0")/security_lib.sh"
e2e_init security_monitor 0 "$1" "$2"
MONITOR=$3
[[ -x $MONITOR ]] || e2e_fail "skylink-monitor not executable: $MONITOR"
security_init
pki="$E2E_TMP/pki"
security_make_pki "$pki"

e2e_start_service netsvc --security-dir "$pki" --clock realtime --time-scale 0.05
svc=$E2E_LAST_PID
"$MONITOR" --domain "$E2E_DOMAIN" --partition "$E2E_PARTITION" --security-dir "$pki" top \
  --sort uav --period-s 0.5 >"$E2E_TMP/top.out" 2>"$E2E_TMP/top.log" &
top_pid=$!
E2E_PIDS+=("$top_pid")
e2e_wait_log "$E2E_TMP/top.log" 'security: on, identity .*CN=monitor' 30 "$top_pid"
e2e_start_agent agent 1-5 --seed-base 1 --policy ucb --timeout-s 60 --security-dir "$pki"
e2e_expect_exit "$E2E_LAST_PID" 120 0 "the secured agent"
e2e_wait_log "$E2E_TMP/top.out" '^UAVs 5: accepted 0 connected 0 disconnected 0 done 5 ' 20 "$top_pid"

# Unsecured: refused by the secured participants, so it hears nothing.
"$MONITOR" --domain "$E2E_DOMAIN" --partition "$E2E_PARTITION" list --json --wait-s 3 \
  >"$E2E_TMP/plain.json" 2>"$E2E_TMP/plain.log" || e2e_fail "the unsecured list exited $?"
grep -q '"uavs":0,' "$E2E_TMP/plain.json" ||
  e2e_fail "an unsecured monitor saw UAVs of a secured fleet: $(cat "$E2E_TMP/plain.json")"
kill -TERM "$top_pid"
e2e_expect_exit "$top_pid" 10 143 "the secured top after SIGTERM"
e2e_stop_service "$svc" netsvc
