#!/usr/bin/env bash
# e2e_monitor_web: `skylink-monitor serve` against a fleet of 100 UAVs, read in a real browser
# (headless Chromium, Debian's `chromium`; the DOM as the page built it, --dump-dom):
#   - during the flight the page shows the 100 UAVs, every one in a state;
#   - at the end it shows all 100 done, and UAV 3's latest KPI (segment, SINR, rate,
#     handovers) equals the last row of the agent's segments.csv, bit for bit;
#   - while the fleet flies, the monitor takes bad and greedy viewers: a malformed request
#     (400), a viewer that asks for the map and never reads, and 100 viewers at once; a second
#     monitor on the same port is refused (exit 1, naming the address). None of it touches the
#     fleet: every UAV finishes, the service drops nothing.
#   bash monitor_web.sh <skylink-netsvc> <skylink-agent> <skylink-monitor>
set -euo pipefail
source "$(dirname "$0")/e2e_lib.sh"
e2e_init monitor_web 0 "$1" "$2"
MONITOR=$3
[[ -x $MONITOR ]] || e2e_fail "skylink-monitor not executable: $MONITOR"
CHROMIUM=$(command -v chromium || true)
[[ -n $CHROMIUM ]] || e2e_fail "no chromium (Debian's package; scripts/install-deps.sh installs it)"

# page_dom <url> <file>: the page's DOM after its scripts ran for 3 s of virtual time.
page_dom() {
  timeout 90 "$CHROMIUM" --headless --no-sandbox --disable-gpu --no-first-run \
    --user-data-dir="$E2E_TMP/chromium" --virtual-time-budget=3000 --dump-dom "$1" \
    >"$2" 2>>"$E2E_TMP/chromium.log" || e2e_fail "chromium could not load $1"
}
# dom_text <file> <id>: the text of the element with that id; dom_value: its data-value.
dom_text() { sed -nE "s/.*id=\"$2\"[^>]*>([^<]*)<.*/\1/p" "$1" | head -n 1; }
dom_value() { sed -nE "s/.*id=\"$2\" data-value=\"([^\"]*)\".*/\1/p" "$1" | head -n 1; }
states=(accepted connected disconnected "done" expired rejected lost)
counted() {
  local s total=0
  for s in "${states[@]}"; do total=$((total + $(dom_text "$1" "count-$s"))); done
  echo "$total"
}

uavs=100
e2e_start_service netsvc --clock realtime --time-scale 0.05
svc=$E2E_LAST_PID
e2e_start monitor "$MONITOR" --domain "$E2E_DOMAIN" --partition "$E2E_PARTITION" serve \
  --http 127.0.0.1:0 --config "$E2E_CONFIG"
monitor_pid=$E2E_LAST_PID
e2e_wait_log "$E2E_TMP/monitor.log" 'serve: http://127\.0\.0\.1:[0-9]+/' 60 "$monitor_pid"
port=$(sed -nE 's/.*serve: http:\/\/127\.0\.0\.1:([0-9]+)\/.*/\1/p' "$E2E_TMP/monitor.log")
url="http://127.0.0.1:$port"

# The same port again: refused, naming it.
code=0
"$MONITOR" --domain "$E2E_DOMAIN" --partition "$E2E_PARTITION" serve --http "127.0.0.1:$port" \
  --config "$E2E_CONFIG" >"$E2E_TMP/second.log" 2>&1 || code=$?
((code == 1)) || e2e_fail "a second monitor on port $port exited $code, expected 1"
grep -qE "cannot listen on 127\.0\.0\.1:$port: .*port in use" "$E2E_TMP/second.log" ||
  e2e_fail "the second monitor did not say why: $(cat "$E2E_TMP/second.log")"

e2e_start_agent agent "1-$uavs" --seed-base 1 --policy ucb --timeout-s 120
agent=$E2E_LAST_PID

# Bad and greedy viewers while the fleet flies.
exec 5<>"/dev/tcp/127.0.0.1/$port"
printf 'NONSENSE / HTTP/1.1\r\n\r\n' >&5
IFS= read -r -t 10 status_line <&5 || e2e_fail "no answer to a malformed request"
[[ $status_line == *" 400 "* ]] || e2e_fail "a malformed request got: $status_line"
exec 5<&-
exec 6<>"/dev/tcp/127.0.0.1/$port"  # asks for the map, then never reads
printf 'GET /api/map HTTP/1.1\r\nHost: x\r\n\r\n' >&6
for ((i = 0; i < 100; ++i)); do
  (
    exec 7<>"/dev/tcp/127.0.0.1/$port"
    printf 'GET /api/fleet?since=0 HTTP/1.1\r\nHost: x\r\n\r\n' >&7
    head -n 1 <&7 >"$E2E_TMP/viewer-$i.status"
  ) &
  E2E_PIDS+=("$!")
done
for ((i = 0; i < 100; ++i)); do
  e2e_wait_log "$E2E_TMP/viewer-$i.status" ' 200 ' 30
done

page_dom "$url/" "$E2E_TMP/flying.html"
grep -q 'data-ready="1"' "$E2E_TMP/flying.html" || e2e_fail "the page never read the fleet"
shown=$(dom_text "$E2E_TMP/flying.html" uav-count)
((shown == uavs)) || e2e_fail "the page shows $shown UAVs during the flight, expected $uavs"
(($(counted "$E2E_TMP/flying.html") == uavs)) || e2e_fail "the state counts do not add up to $uavs"

e2e_expect_exit "$agent" 180 0 "the agent"
exec 6<&-
e2e_check_outputs "$E2E_TMP/agent" 1 "$uavs"

# The end, as the page shows it.
deadline=$((SECONDS + 60))
while :; do
  page_dom "$url/?uav=3" "$E2E_TMP/done.html"
  [[ $(dom_text "$E2E_TMP/done.html" count-done) == "$uavs" ]] && break
  ((SECONDS < deadline)) ||
    e2e_fail "the page shows $(dom_text "$E2E_TMP/done.html" count-done) done, expected $uavs"
  sleep 1
done
[[ $(dom_value "$E2E_TMP/done.html" detail-state) == "done" ]] || e2e_fail "UAV 3 is not shown done"
last=$(tail -n 1 "$E2E_TMP/agent/uav-3/segments.csv")
IFS=, read -r -a row <<<"$last"
same() {  # same <what> <page value> <csv value>: equal as doubles
  awk -v a="$2" -v b="$3" 'BEGIN { exit !(a != "" && a + 0 == b + 0) }' ||
    e2e_fail "UAV 3's $1 on the page is '$2', the agent's segments.csv says $3"
}
same segment "$(dom_value "$E2E_TMP/done.html" detail-segment)" "${row[0]}"
same "mean SINR" "$(dom_value "$E2E_TMP/done.html" detail-sinr)" "${row[17]}"
same "mean rate" "$(dom_value "$E2E_TMP/done.html" detail-rate)" "${row[18]}"
same handovers "$(dom_value "$E2E_TMP/done.html" detail-handovers)" "${row[12]}"

e2e_alive "$monitor_pid" || e2e_fail "the monitor died"
e2e_stop_service "$svc" netsvc
e2e_last_summary netsvc | grep -qE "$E2E_NO_DROPS" ||
  e2e_fail "the service dropped commands: $(e2e_last_summary netsvc)"
