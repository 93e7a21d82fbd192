#!/usr/bin/env bash
# e2e_stress_shards: skylink-stress with 400 UAVs over 2 agent processes against two service
# shards (ids 1-200 and 201-400), UDP only, 10 segments each. Every shard receives every
# UAV's registrations and commands and drops the other shard's (docs/dds.md "Shards"): the
# run must pass with every UAV done, both shards in the report, and no shard reporting
# rejected or lost samples. A smoke test of the sharded setup: the rejections and expiries
# seen with other reader settings only appeared under load (1000 UAVs per shard, the
# paper's scenario), which scripts/stress-shards.sh measures and CI does not.
#   bash stress_shards_smoke.sh <skylink-stress> <skylink-netsvc> <scenario.yaml>
set -euo pipefail
stress=$1 netsvc=$2 config=$3
tmp=$(mktemp -d -t skylink-stress-shards.XXXXXX)
trap 'rm -rf "$tmp"' EXIT

status=0
timeout 240 "$stress" --uavs 400 --procs 2 --shards 2 --udp-only --ramp-s 1 --max-segments 10 \
  --config "$config" --service "$netsvc" --out "$tmp/out" \
  > "$tmp/stdout.txt" 2> "$tmp/stderr.txt" || status=$?
cat "$tmp/stdout.txt"
fail() {
  echo "FAIL: $*" >&2
  tail -n 20 "$tmp/stderr.txt" "$tmp"/out/*.log >&2 || true
  exit 1
}
[[ $status -eq 0 ]] || fail "skylink-stress exited with $status"
grep -q 'verdict        PASS' "$tmp/stdout.txt" || fail "no PASS verdict"
grep -qE 'missions       done 400  expired 0 ' "$tmp/stdout.txt" || fail "not all 400 UAVs done"
grep -qE 'KPIs           segments 4000  lost 0  duplicated 0  out of order 0' \
  "$tmp/stdout.txt" || fail "KPI counts are not 4000 / 0 / 0 / 0"
grep -qE 'shards +0: 1-200 .* 1: 201-400 ' "$tmp/stdout.txt" || fail "no line for the two shards"
for i in 0 1; do
  log=$tmp/out/netsvc-$i.log
  [[ -s $log ]] || fail "$log missing"
  if grep -E 'samples (rejected|lost)' "$log" >&2; then
    fail "shard $i rejected or lost samples"
  fi
done
echo "stress shards smoke: PASS"
