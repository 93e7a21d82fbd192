#!/usr/bin/env bash
# Redraws docs/figures/monitor-web.png: skylink-netsvc on its real-time clock (5 times faster
# than real time), 100 UAVs of the paper's scenario learning with UCB, skylink-monitor serve,
# and headless Chromium's screenshot of the page with UAV 3 selected, after WAIT_S (default
# 40) seconds of flight. Needs the build (scripts/build.sh) and Debian's chromium.
#   bash scripts/monitor-screenshot.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
for p in services/netsvc/skylink-netsvc clients/agent/skylink-agent clients/monitor/skylink-monitor; do
  [ -x "$build/$p" ] || { echo "$0: no $build/$p (build it first)" >&2; exit 2; }
done
command -v chromium >/dev/null || { echo "$0: no chromium (scripts/install-deps.sh)" >&2; exit 2; }
tmp=$(mktemp -d -t skylink-screenshot.XXXXXX)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$tmp"
}
trap cleanup EXIT
domain=$((1 + $$ % 200))
"$build/services/netsvc/skylink-netsvc" --domain "$domain" --clock realtime --time-scale 0.2 \
  >"$tmp/netsvc.log" 2>&1 &
pids+=("$!")
"$build/clients/monitor/skylink-monitor" --domain "$domain" serve --http 127.0.0.1:0 \
  >"$tmp/monitor.log" 2>&1 &
pids+=("$!")
port=""
for _ in $(seq 1 600); do
  grep -q "ready: domain=" "$tmp/netsvc.log" &&
    port=$(sed -nE 's/.*serve: http:\/\/127\.0\.0\.1:([0-9]+)\/.*/\1/p' "$tmp/monitor.log")
  [ -n "$port" ] && break
  sleep 0.2
done
[ -n "$port" ] || { echo "$0: the service or the monitor did not start" >&2; tail "$tmp"/*.log >&2; exit 1; }
"$build/clients/agent/skylink-agent" --domain "$domain" --uavs 1-100 --policy ucb --seed-base 1 \
  --out "$tmp/agents" >"$tmp/agent.log" 2>&1 &
pids+=("$!")
sleep "${WAIT_S:-40}"
mkdir -p docs/figures
chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --user-data-dir="$tmp/chromium" \
  --window-size=1300,930 --virtual-time-budget=4000 \
  --screenshot="$PWD/docs/figures/monitor-web.png" "http://127.0.0.1:$port/?uav=3" \
  2>"$tmp/chromium.log"
echo "wrote docs/figures/monitor-web.png"
