#!/usr/bin/env bash
# Throughput of two builds in the same run: skylink-stress of build A and of build B, taking
# turns (A B A B ...), REPS runs each (default 3), on the same configuration. Prints one line per
# run, the median of each figure per build, and the ratio B / A of the medians.
#   bash scripts/stress-ab.sh OLD_BUILD_DIR NEW_BUILD_DIR NAME -- <skylink-stress options>
# e.g. bash scripts/stress-ab.sh ../old/build build u1000 -- --uavs 1000 --procs 4 --max-segments 20 --ramp-s 2
# Each build's skylink-stress starts the skylink-netsvc of its own build. A_OPTS and B_OPTS add
# options to one side only, e.g. the same build twice with B_OPTS="--delivery batch". Outputs
# in out/stress-ab/<NAME>-<a|b>-<run>/.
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
    build=$build_a side_opts=${A_OPTS:-}
    [ "$side" = b ] && build=$build_b side_opts=${B_OPTS:-}
    dir="$out/$name-$side-$r"
    rm -rf "$dir"
    # shellcheck disable=SC2086 # side_opts is a list of options
    "$build/clients/stress/skylink-stress" "$@" $side_opts --out "$dir" > "$dir.txt" 2> "$dir.err" ||
      echo "$name-$side-$r: skylink-stress exited with $? (see $dir.txt)"
  done
done
python3 scripts/stress_table.py "$out" "$name" "$reps" a b
