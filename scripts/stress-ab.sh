#!/usr/bin/env bash
# Throughput of two builds in the same run: skylink-stress of build A and of build B, taking
# turns (A B A B ...), REPS runs each (default 3), on the same configuration. Prints one line per
# run, the median of each figure per build, and the ratio B / A of the medians.
#   bash scripts/stress-ab.sh OLD_BUILD_DIR NEW_BUILD_DIR NAME -- <skylink-stress options>
# e.g. bash scripts/stress-ab.sh ../old/build build u1000 -- --uavs 1000 --procs 4 --max-segments 20 --ramp-s 2
# Each build's skylink-stress starts the skylink-netsvc of its own build. Outputs in
# out/stress-ab/<NAME>-<a|b>-<run>/.
set -euo pipefail
cd "$(dirname "$0")/.."
usage() {
  echo "usage: $0 BUILD_A BUILD_B NAME -- <skylink-stress options>" >&2
  exit 2
}
[ $# -ge 4 ] || usage
build_a=$1 build_b=$2 name=$3
shift 3
[ "$1" = "--" ] || usage
shift
reps=${REPS:-3}
out=out/stress-ab
for b in "$build_a" "$build_b"; do
  [ -x "$b/clients/stress/skylink-stress" ] || {
    echo "$0: no $b/clients/stress/skylink-stress (build it first)" >&2
    exit 2
  }
done
mkdir -p "$out"
for r in $(seq 1 "$reps"); do
  for side in a b; do
    build=$build_a
    [ "$side" = b ] && build=$build_b
    dir="$out/$name-$side-$r"
    rm -rf "$dir"
    "$build/clients/stress/skylink-stress" "$@" --out "$dir" > "$dir.txt" 2> "$dir.err" ||
      echo "$name-$side-$r: skylink-stress exited with $? (see $dir.txt)"
  done
done
python3 - "$out" "$name" "$reps" <<'PY'
import json, statistics, sys
out, name, reps = sys.argv[1], sys.argv[2], int(sys.argv[3])
cols = [("segments", lambda j: j["kpis"]["segments"]),
        ("lost", lambda j: j["kpis"]["lost"]),
        ("seg/s", lambda j: j["throughput"]["segments_per_s"]),
        ("p50 ms", lambda j: j["loop_ms"]["p50"]),
        ("p99 ms", lambda j: j["loop_ms"]["p99"]),
        ("svc us/seg", lambda j: j["service"]["cpu_us_per_segment"]),
        ("agents us/seg", lambda j: j["agents"]["cpu_us_per_segment"]),
        ("svc peak MiB", lambda j: j["service"]["end"]["peak_rss_kib"] / 1024)]
print("| run | " + " | ".join(c for c, _ in cols) + " | verdict |")
print("|---" * (len(cols) + 2) + "|")
medians = {}
for side in "ab":
    rows = []
    for r in range(1, reps + 1):
        try:
            j = json.load(open(f"{out}/{name}-{side}-{r}/stress.json"))
        except OSError:
            continue
        rows.append(j)
        print(f"| {name}-{side}-{r} | " + " | ".join(f"{f(j):.4g}" for _, f in cols) +
              f" | {'PASS' if not j['problems'] else 'FAIL'} |")
    if rows:
        medians[side] = [statistics.median(f(j) for j in rows) for _, f in cols]
        print(f"| **{name}-{side} median** | " + " | ".join(f"{m:.4g}" for m in medians[side]) +
              " | |")
if len(medians) == 2:
    ratio = [b / a if a else float("nan") for a, b in zip(medians["a"], medians["b"])]
    print(f"| **{name} b / a** | " + " | ".join(f"{x:.3f}" for x in ratio) + " | |")
PY
