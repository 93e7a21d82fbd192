#!/usr/bin/env bash
# e2e_monitor: skylink-monitor watches a fleet of 5 UAVs (the service on its real-time clock,
# 20 times faster than real time, so that the flight lasts a few seconds):
#   - bad options are refused with exit 2, naming the option, the value and the range;
#   - `echo --uav 3 --json`, started before the fleet, prints every KPI of UAV 3, and each
#     field equals the agent's segments.csv for that UAV, bit for bit;
#   - `list --json` during the flight counts the service's and the agent's endpoints and the
#     5 UAVs in flight; `hz` sees KPIs flowing; `top --once` has one row per UAV;
#   - a `top` that ran through the flight shows all 5 done at the end.
#   bash monitor.sh <skylink-netsvc> <skylink-agent> <skylink-monitor>
set -euo pipefail
source "$(dirname "$0")/e2e_lib.sh"
e2e_init monitor 0 "$1" "$2"
MONITOR=$3
[[ -x $MONITOR ]] || e2e_fail "skylink-monitor not executable: $MONITOR"
monitor() { "$MONITOR" --domain "$E2E_DOMAIN" --partition "$E2E_PARTITION" "$@"; }
# monitor_bg <name> <args...>: in the background, stdout in <name>.out, stderr in <name>.log.
monitor_bg() {
  local name=$1
  shift
  # The binary itself, not through monitor(): $! must be its pid, for the signals below.
  "$MONITOR" --domain "$E2E_DOMAIN" --partition "$E2E_PARTITION" "$@" \
    >"$E2E_TMP/$name.out" 2>"$E2E_TMP/$name.log" &
  E2E_LAST_PID=$!
  E2E_PIDS+=("$E2E_LAST_PID")
}

# Bad input: exit 2 and a line naming the option, its value and what is allowed.
expect_refused() {
  local pattern=$1 code=0
  shift
  "$MONITOR" "$@" >"$E2E_TMP/refused.out" 2>"$E2E_TMP/refused.log" || code=$?
  ((code == 2)) || e2e_fail "skylink-monitor $* exited $code, expected 2"
  grep -qE -- "$pattern" "$E2E_TMP/refused.log" ||
    e2e_fail "skylink-monitor $*: no /$pattern/ in: $(cat "$E2E_TMP/refused.log")"
}
expect_refused '--domain.*999.*0\.\.232' --domain 999 list --wait-s 0
expect_refused '--sort.*speed.*sinr, disconnected, handovers or uav' top --sort speed --once
expect_refused '--disconnected-rho-d.*1\.5.*\[0, 1\]' top --disconnected-rho-d 1.5 --once
expect_refused '--period-s.*0.*\[0\.1, 3600\]' hz --period-s 0
expect_refused '--timeout-s.*-1.*> 0 s' echo --uav 3 --timeout-s -1

uavs=5
e2e_start_service netsvc --clock realtime --time-scale 0.05
svc=$E2E_LAST_PID
monitor_bg echo echo --uav 3 --json --timeout-s 60
echo_pid=$E2E_LAST_PID
e2e_wait_log "$E2E_TMP/echo.log" "uav=3: [1-9][0-9]* KPI writer\(s\) matched" 30 "$echo_pid"
monitor_bg top_live top --sort uav --period-s 0.5
top_pid=$E2E_LAST_PID

e2e_start_agent agent "1-$uavs" --seed-base 1 --policy ucb --timeout-s 60
agent=$E2E_LAST_PID
e2e_wait_log "$E2E_TMP/echo.out" '"segment_index":1,' 30 "$echo_pid"

# During the flight.
monitor list --json --wait-s 1.5 >"$E2E_TMP/list.json" 2>"$E2E_TMP/list.log" ||
  e2e_fail "list exited $?"
list=$(cat "$E2E_TMP/list.json")
grep -qE '"topic":"skylink/link_kpi","type":"skylink::msg::LinkKpi","writers":1,"readers":[1-9]' \
  <<<"$list" || e2e_fail "list: link_kpi does not show the service's writer and a reader: $list"
grep -qE '"topic":"skylink/registration","type":"skylink::msg::Registration","writers":1,"readers":1' \
  <<<"$list" || e2e_fail "list: registration does not show the agent's writer: $list"
grep -qE "\"uavs\":$uavs," <<<"$list" || e2e_fail "list: not $uavs UAVs: $list"
state() { sed -nE "s/.*\"$1\":([0-9]+).*/\1/p" <<<"$list"; }
flying=$(($(state accepted) + $(state connected) + $(state disconnected)))
((flying + $(state "done") == uavs)) || e2e_fail "list: $uavs UAVs not all flying or done: $list"
((flying > 0)) || e2e_fail "list: no UAV in flight during the flight: $list"

monitor hz --period-s 0.5 --window-s 1 --count 2 >"$E2E_TMP/hz.out" 2>"$E2E_TMP/hz.log" ||
  e2e_fail "hz exited $?"
rate=$(tail -n 1 "$E2E_TMP/hz.out" | sed -nE 's/^link_kpi ([0-9.]+)\/s .*/\1/p')
[[ -n $rate ]] || e2e_fail "hz: unexpected output: $(cat "$E2E_TMP/hz.out")"
awk -v r="$rate" 'BEGIN { exit !(r > 0) }' || e2e_fail "hz: no KPI flowing during the flight"

monitor top --once --wait-s 1 --sort uav >"$E2E_TMP/top.out" 2>"$E2E_TMP/top.log" ||
  e2e_fail "top exited $?"
grep -qE "^UAVs $uavs: " "$E2E_TMP/top.out" || e2e_fail "top: $(cat "$E2E_TMP/top.out")"
rows=$(awk 'NR > 2 && $1 ~ /^[0-9]+$/ { printf "%s ", $1 }' "$E2E_TMP/top.out")
[[ $rows == "1 2 3 4 5 " ]] || e2e_fail "top: rows are '$rows', expected 1..5"

e2e_expect_exit "$agent" 120 0 "the agent"
e2e_expect_exit "$echo_pid" 30 0 "echo (it stops at the done KPI)"

# echo's KPIs against the agent's segments.csv, field by field (awk compares the numbers as
# doubles: equal text is not needed, equal values are).
segments=$(e2e_segments)
csv="$E2E_TMP/agent/uav-3/segments.csv"
awk -v segments="$segments" '
  BEGIN { FS = "," }
  FNR == NR { if (FNR > 1) for (i = 1; i <= NF; ++i) row[$1, i] = $i; next }
  {
    line = $0; gsub(/[{}"]/, "", line)
    n = split(line, pairs, ",")
    delete k
    for (i = 1; i <= n; ++i) { split(pairs[i], kv, ":"); k[kv[1]] = kv[2] }
    if (k["uav_id"] != 3) { print "KPI of uav " k["uav_id"]; bad = 1 }
    s = k["segment_index"]
    if (s != seen) { print "KPI " seen " missing or out of order, got " s; bad = 1 }
    seen = s + 1
    split("duration_s:6 distance_m:7 energy_J:8 mean_power_W:9 rho_d:11 ho_count_segment:12 " \
          "ho_count_total:13 ho_failures_segment:14 rlf_count_segment:15 ping_pongs_segment:16 " \
          "interruption_s:17 mean_sinr_dB:18 mean_rate_bps:19 x_m:22 y_m:23", cols, " ")
    for (c in cols) {
      split(cols[c], fc, ":")
      if (k[fc[1]] + 0 != row[s, fc[2]] + 0) {
        print "segment " s ": " fc[1] " " k[fc[1]] " in echo, " row[s, fc[2]] " in segments.csv"
        bad = 1
      }
    }
    cell = k["serving_cell"] == -1 ? "" : k["serving_cell"]
    if (cell != row[s, 24]) { print "segment " s ": serving_cell " cell " vs " row[s, 24]; bad = 1 }
    if ((k["done"] == "true") != (s == segments - 1)) { print "segment " s ": done " k["done"]; bad = 1 }
  }
  END {
    if (seen != segments) { print "echo printed " seen " KPIs, the mission has " segments; bad = 1 }
    exit bad
  }' "$csv" "$E2E_TMP/echo.out" >"$E2E_TMP/compare.log" ||
  e2e_fail "echo --json differs from $csv: $(head -n 5 "$E2E_TMP/compare.log")"

# The live top saw the whole fleet finish.
e2e_wait_log "$E2E_TMP/top_live.out" "^UAVs $uavs: accepted 0 connected 0 disconnected 0 done $uavs " 10 \
  "$top_pid"
kill -TERM "$top_pid"
e2e_expect_exit "$top_pid" 10 143 "top after SIGTERM"
e2e_stop_service "$svc" netsvc
