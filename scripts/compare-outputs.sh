#!/usr/bin/env bash
# Byte-for-byte comparison of two builds' outputs on the same seeds: `skylink fly`
# (segments.csv, samples.csv; UCB and random), `skylink sweep` (sweep.csv) and a lock-step
# fleet over DDS (skylink-netsvc + skylink-agent, every UAV's segments.csv). Prints one line per
# file, `same` or `DIFFERS`, and exits 1 if any file differs.
#   bash scripts/compare-outputs.sh OLD_BUILD_DIR NEW_BUILD_DIR [OUT]   # OUT: out/compare
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 2 ] || {
  echo "usage: $0 BUILD_A BUILD_B [OUT]" >&2
  exit 2
}
build_a=$1 build_b=$2 out=${3:-out/compare}
uavs=${UAVS:-10}
for b in "$build_a" "$build_b"; do
  for p in clients/cli/skylink services/netsvc/skylink-netsvc clients/agent/skylink-agent; do
    [ -x "$b/$p" ] || {
      echo "$0: no $b/$p (build it first)" >&2
      exit 2
    }
  done
done
rm -rf "${out:?}/a" "${out:?}/b"

run_side() {  # side, build
  local side=$1 build=$2 dir="$out/$1" domain=$(( ($$ + ${#1}) % 200 + 1 ))
  [ "$side" = b ] && domain=$(( (domain + 7) % 200 + 1 ))
  mkdir -p "$dir"
  "$build/clients/cli/skylink" -q fly --policy ucb --seed 5 --no-plot --out "$dir/fly-ucb"
  "$build/clients/cli/skylink" -q fly --policy random --seed 9 --no-plot --out "$dir/fly-random"
  "$build/clients/cli/skylink" -q sweep --param beta_h --values 0,1 --runs 4 --no-plot \
    --out "$dir/sweep"
  "$build/services/netsvc/skylink-netsvc" --domain "$domain" > "$dir/netsvc.log" 2>&1 &
  local svc=$!
  "$build/clients/agent/skylink-agent" --domain "$domain" --uavs "1-$uavs" --seed-base 1 \
    --policy ucb --out "$dir/dds" --timeout-s 300 -q || echo "side $side: skylink-agent failed"
  kill -TERM "$svc" 2>/dev/null || true
  wait "$svc" 2>/dev/null || true
}
run_side a "$build_a"
run_side b "$build_b"

status=0
while IFS= read -r file; do
  rel=${file#"$out/a/"}
  if cmp -s "$file" "$out/b/$rel"; then
    echo "same     $rel"
  else
    echo "DIFFERS  $rel"
    status=1
  fi
done < <(find "$out/a" \( -name segments.csv -o -name samples.csv -o -name sweep.csv \) | sort)
n=$(find "$out/a" \( -name segments.csv -o -name samples.csv -o -name sweep.csv \) | wc -l)
[ "$n" -gt 0 ] || { echo "no output files compared" >&2; exit 1; }
echo "$n files compared"
exit $status
