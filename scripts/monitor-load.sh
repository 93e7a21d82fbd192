#!/usr/bin/env bash
# What watching the fleet costs it: skylink-stress on its own, and with skylink-monitor serve
# attached to its domain plus VIEWERS (default 10) viewers polling the page's /api/fleet every
# 400 ms as the page does (bench/skylink_monitor_viewers), taking turns, REPS runs each
# (default 3). Prints one line per run and the medians: segments/s of both, their ratio, the
# monitor's CPU and peak RSS, the viewers' update rate, payload per update and answer time.
#   bash scripts/monitor-load.sh BUILD_DIR NAME -- <skylink-stress options>
# e.g. bash scripts/monitor-load.sh build u10k -- --uavs 10000 --procs 4 --max-segments 50 --ramp-s 5
# Outputs in out/monitor-load/<NAME>-<plain|watched>-<run>/.
set -euo pipefail
cd "$(dirname "$0")/.."
usage() {
  echo "usage: $0 BUILD_DIR NAME -- <skylink-stress options>" >&2
  exit 2
}
[ $# -ge 3 ] || usage
build=$1 name=$2
shift 2
[ "$1" = "--" ] || usage
shift
reps=${REPS:-3} viewers=${VIEWERS:-10}
stress=$build/clients/stress/skylink-stress
monitor=$build/clients/monitor/skylink-monitor
viewer_bin=$build/bench/skylink_monitor_viewers
for p in "$stress" "$monitor" "$viewer_bin"; do
  [ -x "$p" ] || { echo "$0: no $p (build it first)" >&2; exit 2; }
done
out=out/monitor-load
mkdir -p "$out"

# cpu_s_and_hwm_kib <pid>: "user+system seconds, VmHWM KiB" of a running process.
cpu_s_and_hwm_kib() {
  local ticks hwm
  ticks=$(awk '{ print $14 + $15 }' "/proc/$1/stat")
  hwm=$(awk '/^VmHWM:/ { print $2 }' "/proc/$1/status")
  echo "$(awk -v t="$ticks" -v hz="$(getconf CLK_TCK)" 'BEGIN { printf "%.2f", t / hz }') $hwm"
}

run_plain() {
  "$stress" "$@" --domain "$domain" --out "$dir" >"$dir.txt" 2>"$dir.err" ||
    echo "$dir: skylink-stress exited with $?"
}

run_watched() {
  "$monitor" --domain "$domain" serve --http 127.0.0.1:0 >"$dir.monitor.log" 2>&1 &
  local monitor_pid=$! port="" viewers_pid
  for _ in $(seq 1 300); do
    port=$(sed -nE 's/.*serve: http:\/\/127\.0\.0\.1:([0-9]+)\/.*/\1/p' "$dir.monitor.log")
    [ -n "$port" ] && break
    sleep 0.1
  done
  [ -n "$port" ] || { echo "$dir: the monitor did not start" >&2; kill "$monitor_pid"; return; }
  "$viewer_bin" --port "$port" --viewers "$viewers" --duration-s 3600 >"$dir.viewers.json" &
  viewers_pid=$!
  run_plain "$@"
  kill -TERM "$viewers_pid"
  wait "$viewers_pid" || true
  cpu_s_and_hwm_kib "$monitor_pid" >"$dir.monitor.usage"
  kill -TERM "$monitor_pid"
  wait "$monitor_pid" || true
}

for r in $(seq 1 "$reps"); do
  # Turns: plain first in odd runs, watched first in even ones.
  sides="plain watched"
  [ $((r % 2)) -eq 0 ] && sides="watched plain"
  for side in $sides; do
    dir="$out/$name-$side-$r"
    rm -rf "$dir" "$dir".*
    domain=$((100 + r * 2 + (${#side} % 2)))
    "run_$side" "$@"
  done
done
python3 - "$out" "$name" "$reps" <<'PY'
import json, statistics, sys
out, name, reps = sys.argv[1], sys.argv[2], int(sys.argv[3])
def stress(side, r):
    with open(f"{out}/{name}-{side}-{r}/stress.json") as f:
        j = json.load(f)
    return j["throughput"]["segments_per_s"], j["loop_ms"]["p99"], not j["problems"]
rows = {"plain": [], "watched": []}
for r in range(1, reps + 1):
    for side in rows:
        seg, p99, ok = stress(side, r)
        extra = ""
        if side == "watched":
            cpu, hwm = open(f"{out}/{name}-watched-{r}.monitor.usage").read().split()
            v = json.load(open(f"{out}/{name}-watched-{r}.viewers.json"))
            extra = (f"  monitor CPU {float(cpu):.1f} s, peak RSS {int(hwm) / 1024:.1f} MiB;"
                     f" viewers {v['updates_per_s_per_viewer']['min']:.2f}-"
                     f"{v['updates_per_s_per_viewer']['p50']:.2f} updates/s each,"
                     f" {v['bytes_per_busy_update']['p50'] / 1024:.1f} KiB p50 per update in flight"
                     f" ({v['bytes_per_busy_update']['max'] / 1024:.1f} max),"
                     f" answer p50/p99 {v['answer_ms']['p50']:.1f}/{v['answer_ms']['p99']:.1f} ms,"
                     f" {v['failures']} failed")
        rows[side].append(seg)
        print(f"{name}-{side}-{r}: {seg:,.0f} segments/s, loop p99 {p99:.1f} ms,"
              f" {'PASS' if ok else 'FAIL'}{extra}")
plain, watched = statistics.median(rows["plain"]), statistics.median(rows["watched"])
print(f"median: plain {plain:,.0f}, watched {watched:,.0f} segments/s; watched / plain {watched / plain:.3f}")
PY
