#!/usr/bin/env bash
# skylink-stress against Fast DDS's own ceiling, in the same run: REPS (default 3) turns of
# skylink_dds_ceiling (the service answering from its listener, then through one worker thread
# as skylink-netsvc does) and skylink-stress, taking turns (ceiling, ceiling-thread, stress,
# ceiling, ...). The ceiling gets the stress run's --uavs, --procs and --udp-only, and its
# --max-segments as --segments (the same lock-step length). Prints one row per run, the median
# of each figure per variant, and the ratio stress / ceiling of the medians.
#   bash scripts/ceiling-vs-stress.sh BUILD_DIR NAME [REPS] -- <skylink-stress options>
# e.g. bash scripts/ceiling-vs-stress.sh build u1000 3 -- --uavs 1000 --procs 4 --max-segments 20 --ramp-s 2
# Outputs in out/ceiling/NAME/: ceiling-<r>.json, ceiling-thread-<r>.json, stress-<r>/ (the
# --out of skylink-stress), each run's stdout and stderr, and table.md.
# The CPU columns count as skylink-stress does: the service from its endpoints' creation to the
# stop, each agent process over its whole life (the ceiling's *_process_cpu_us_per_segment).
set -euo pipefail
cd "$(dirname "$0")/.."
usage() {
  echo "usage: $0 BUILD_DIR NAME [REPS] -- <skylink-stress options>" >&2
  exit 2
}
[ $# -ge 3 ] || usage
build=$1 name=$2
shift 2
reps=3
if [ "$1" != "--" ]; then
  reps=$1
  shift
fi
[[ $reps =~ ^[1-9][0-9]*$ ]] || {
  echo "$0: REPS: got '$reps', allowed a whole number >= 1" >&2
  exit 2
}
if [ $# -lt 1 ] || [ "$1" != "--" ]; then
  usage
fi
shift
stress=$build/clients/stress/skylink-stress
ceiling=$build/bench/skylink_dds_ceiling
for bin in "$stress" "$ceiling"; do
  [ -x "$bin" ] || {
    echo "$0: no $bin (build it first)" >&2
    exit 2
  }
done

# The ceiling's options from the stress options: the same fleet and transport; skylink-stress's
# defaults where it is not given (--uavs 1000, --procs 4, --max-segments 50).
uavs=1000 procs=4 segments=50 udp=()
args=("$@")
for ((i = 0; i < ${#args[@]}; i++)); do
  arg=${args[i]} next=${args[i + 1]:-}
  case $arg in
    --uavs) uavs=$next ;;
    --uavs=*) uavs=${arg#*=} ;;
    --procs) procs=$next ;;
    --procs=*) procs=${arg#*=} ;;
    --max-segments) segments=$next ;;
    --max-segments=*) segments=${arg#*=} ;;
    --udp-only) udp=(--udp-only) ;;
    --out | --out=*)
      echo "$0: --out is this script's (out/ceiling/$name/stress-<run>)" >&2
      exit 2
      ;;
  esac
done
ceiling_args=(--uavs "$uavs" --procs "$procs" --segments "$segments" "${udp[@]}")

out=out/ceiling/$name
mkdir -p "$out"
echo "ceiling: ${ceiling_args[*]}"
echo "stress:  $*"
for r in $(seq 1 "$reps"); do
  for variant in ceiling ceiling-thread; do
    extra=()
    [ "$variant" = ceiling-thread ] && extra=(--service-thread)
    "$ceiling" "${ceiling_args[@]}" "${extra[@]}" --json "$out/$variant-$r.json" \
      > "$out/$variant-$r.txt" 2> "$out/$variant-$r.err" ||
      echo "$name $variant-$r: skylink_dds_ceiling exited with $? (see $out/$variant-$r.err)"
    cat "$out/$variant-$r.txt"
  done
  dir=$out/stress-$r
  rm -rf "$dir"
  "$stress" "$@" --out "$dir" > "$dir.txt" 2> "$dir.err" ||
    echo "$name stress-$r: skylink-stress exited with $? (see $dir.txt)"
  grep -E 'throughput|loop \[ms\]|verdict|FAIL' "$dir.txt" || true
done

python3 - "$out" "$name" "$reps" <<'EOF' | tee "$out/table.md"
import json
import statistics
import sys

out, name, reps = sys.argv[1], sys.argv[2], int(sys.argv[3])
# (column, ceiling JSON field, skylink-stress stress.json path)
COLUMNS = [
    ("segments", "kpis_taken", ("kpis", "segments")),
    ("seg/s", "segments_per_s", ("throughput", "segments_per_s")),
    ("p50 ms", "loop_p50_ms", ("loop_ms", "p50")),
    ("p99 ms", "loop_p99_ms", ("loop_ms", "p99")),
    ("svc us/seg", "service_process_cpu_us_per_segment", ("service", "cpu_us_per_segment")),
    ("agents us/seg", "agent_process_cpu_us_per_segment", ("agents", "cpu_us_per_segment")),
]


def load(variant, run):
    path = f"{out}/{variant}-{run}/stress.json" if variant == "stress" else f"{out}/{variant}-{run}.json"
    try:
        with open(path) as f:
            j = json.load(f)
    except (OSError, ValueError):
        return None
    if variant == "stress":
        values = []
        for _, _, (a, b) in COLUMNS:
            values.append(j[a][b])
    else:
        values = [j[field] for _, field, _ in COLUMNS]
    return values, not j["problems"]


print("| run | " + " | ".join(c for c, _, _ in COLUMNS) + " | verdict |")
print("|---" * (len(COLUMNS) + 2) + "|")
medians = {}
for variant in ("ceiling", "ceiling-thread", "stress"):
    rows = []
    for r in range(1, reps + 1):
        got = load(variant, r)
        if got is None:
            print(f"| {name} {variant}-{r} | (no result) |" + " |" * len(COLUMNS))
            continue
        values, ok = got
        rows.append(values)
        cells = " | ".join(f"{v:.4g}" for v in values)
        print(f"| {name} {variant}-{r} | {cells} | {'PASS' if ok else 'FAIL'} |")
    if rows:
        medians[variant] = [statistics.median(col) for col in zip(*rows)]
        cells = " | ".join(f"{m:.4g}" for m in medians[variant])
        print(f"| **{name} {variant} median** | {cells} | |")
for base in ("ceiling", "ceiling-thread"):
    if base in medians and "stress" in medians:
        ratio = [s / c if c else float("nan") for c, s in zip(medians[base], medians["stress"])]
        cells = " | ".join(f"{x:.3f}" for x in ratio)
        print(f"| **{name} stress / {base}** | {cells} | |")
EOF
