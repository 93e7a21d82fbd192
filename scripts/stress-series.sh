#!/usr/bin/env bash
# The DDS figures of docs/performance.md, each a skylink-stress run repeated REPS times
# (default 3); prints one line per run and the median of each figure per configuration.
#   bash scripts/stress-series.sh loop      # round trip at 1, 100, 1000 UAVs (lock-step)
#   bash scripts/stress-series.sh scale     # 100, 1000, 10000 UAVs, 4 agent processes
#   bash scripts/stress-series.sh realtime  # 1000 UAVs, real time, ~1 segment/s each
# Outputs in out/stress-series/<configuration>-<run>/ (stress.json, timeline.csv, ...).
set -euo pipefail
cd "$(dirname "$0")/.."
stress=build/clients/stress/skylink-stress
reps=${REPS:-3}
out=out/stress-series
series=${1:-loop}

run() {  # name, then skylink-stress options
  local name=$1
  shift
  for r in $(seq 1 "$reps"); do
    "$stress" "$@" --out "$out/$name-$r" > "$out/$name-$r.txt" 2> "$out/$name-$r.err" ||
      echo "$name-$r: skylink-stress exited with $? (see $out/$name-$r.txt)"
  done
}

mkdir -p "$out"
case $series in
  loop)
    run u1 --uavs 1 --procs 1 --max-segments 200 --ramp-s 0
    run u100 --uavs 100 --procs 1 --max-segments 200 --ramp-s 0
    run u1000 --uavs 1000 --procs 4 --max-segments 50 --ramp-s 0
    names="u1 u100 u1000"
    ;;
  scale)
    run s100 --uavs 100 --procs 4 --max-segments 20 --ramp-s 1
    run s1000 --uavs 1000 --procs 4 --max-segments 20 --ramp-s 2
    run s10000 --uavs 10000 --procs 4 --max-segments 20 --ramp-s 10 --duration-s 600
    names="s100 s1000 s10000"
    ;;
  realtime)
    run rt1000 --uavs 1000 --procs 4 --max-segments 20 --ramp-s 5 --clock realtime \
      --time-scale 0.2
    names="rt1000"
    ;;
  *)
    echo "usage: $0 loop|scale|realtime" >&2
    exit 2
    ;;
esac
python3 - "$out" "$reps" $names <<'PY'
import json, statistics, sys
out, reps, names = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
cols = [("segments", lambda j: j["kpis"]["segments"]),
        ("lost", lambda j: j["kpis"]["lost"]),
        ("seg/s", lambda j: j["throughput"]["segments_per_s"]),
        ("sustained/s", lambda j: j["throughput"]["sustained_segments_per_s"]),
        ("p50 ms", lambda j: j["loop_ms"]["p50"]),
        ("p99 ms", lambda j: j["loop_ms"]["p99"]),
        ("late p99 ms", lambda j: j.get("lateness_ms", {}).get("p99", float("nan"))),
        ("svc us/seg", lambda j: j["service"]["cpu_us_per_segment"]),
        ("agents us/seg", lambda j: j["agents"]["cpu_us_per_segment"]),
        ("svc idle MiB", lambda j: j["service"]["idle"]["rss_kib"] / 1024),
        ("svc peak MiB", lambda j: j["service"]["end"]["peak_rss_kib"] / 1024),
        ("KiB/UAV", lambda j: j["service"]["kib_per_uav"])]
print("| run | " + " | ".join(c for c, _ in cols) + " | verdict |")
print("|---" * (len(cols) + 2) + "|")
for name in names:
    rows = []
    for r in range(1, reps + 1):
        try:
            j = json.load(open(f"{out}/{name}-{r}/stress.json"))
        except OSError:
            continue
        rows.append(j)
        print(f"| {name}-{r} | " + " | ".join(f"{f(j):.4g}" for _, f in cols) +
              f" | {'PASS' if not j['problems'] else 'FAIL'} |")
    if rows:
        print(f"| **{name} median** | " +
              " | ".join(f"{statistics.median(f(j) for j in rows):.4g}" for _, f in cols) + " | |")
PY
