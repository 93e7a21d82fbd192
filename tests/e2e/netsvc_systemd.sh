#!/usr/bin/env bash
# e2e_netsvc_systemd: skylink-netsvc speaks systemd's Type=notify protocol. With NOTIFY_SOCKET
# pointing at skylink-notify-listen (a stand-in for systemd) and a 1 s watchdog, the service
# sends READY=1 with a STATUS= line once it serves, WATCHDOG=1 pings at least every half
# second, a STATUS= that counts the UAVs of a fleet that flew, and STOPPING=1 on SIGTERM.
# The container's health check (deploy/launch/skylink-launch.sh health) passes against its
# /metrics while it serves, and fails once it stopped.
#   bash netsvc_systemd.sh <skylink-netsvc> <skylink-agent> <skylink-notify-listen>
set -euo pipefail
source "$(dirname "$0")/e2e_lib.sh"
e2e_init netsvc_systemd 0 "$1" "$2"
LISTEN=$3
socket="$E2E_TMP/notify.sock"
e2e_start notify "$LISTEN" "$socket"
e2e_wait_log "$E2E_TMP/notify.log" '^listening$' 10 "$E2E_LAST_PID"

NOTIFY_SOCKET=$socket WATCHDOG_USEC=1000000 e2e_start_service netsvc --metrics 127.0.0.1:0
svc=$E2E_LAST_PID
port=$(sed -nE 's/.*metrics: http:\/\/127\.0\.0\.1:([0-9]+)\/metrics.*/\1/p' "$E2E_TMP/netsvc.log")
[[ -n $port ]] || e2e_fail "the service did not say where its metrics are"
launcher="$(dirname "$0")/../../deploy/launch/skylink-launch.sh"
e2e_wait_log "$E2E_TMP/notify.log" '^READY=1$' 10
e2e_wait_log "$E2E_TMP/notify.log" '^STATUS=serving: 0 UAVs flying, 0 registered; ' 10
e2e_start_agent agent 1-5 --seed-base 1 --policy ucb --timeout-s 60
e2e_expect_exit "$E2E_LAST_PID" 120 0 "the agent"
e2e_wait_log "$E2E_TMP/notify.log" '^STATUS=serving: .* 5 done, 0 expired since start; ' 10
pings=$(grep -c '^WATCHDOG=1$' "$E2E_TMP/notify.log")
sleep 1.5
more=$(($(grep -c '^WATCHDOG=1$' "$E2E_TMP/notify.log") - pings))
((more >= 2)) || e2e_fail "$more watchdog pings in 1.5 s with WatchdogSec=1 s, expected >= 2"
SKYLINK_METRICS=127.0.0.1:$port bash "$launcher" health 2>"$E2E_TMP/health.log" ||
  e2e_fail "the health check failed against a serving service: $(cat "$E2E_TMP/health.log")"
e2e_stop_service "$svc" netsvc
grep -q '^STOPPING=1$' "$E2E_TMP/notify.log" || e2e_fail "no STOPPING=1 on SIGTERM"
code=0
bash "$launcher" health --metrics "127.0.0.1:$port" 2>"$E2E_TMP/health.log" || code=$?
((code == 1)) || e2e_fail "the health check of a stopped service exited $code, expected 1"
grep -q "health: no answer from http://127.0.0.1:$port/metrics" "$E2E_TMP/health.log" ||
  e2e_fail "the failed health check did not say why: $(cat "$E2E_TMP/health.log")"
