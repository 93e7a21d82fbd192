#!/usr/bin/env bash
# dds_ceiling_smoke: skylink_dds_ceiling with 20 UAVs over 2 agent processes, 5 segments each,
# in both service modes (from the listener, and through one worker thread). Passes when it
# exits 0 and its JSON says that all 20 x 5 KPIs were taken and a rate was measured; no timing
# is asserted.
#   bash dds_ceiling_smoke.sh <skylink_dds_ceiling>
set -euo pipefail
ceiling=$1
tmp=$(mktemp -d -t skylink-dds-ceiling-smoke.XXXXXX)
trap 'rm -rf "$tmp"' EXIT

fail() {
  echo "FAIL: $*" >&2
  cat "$tmp"/*.err >&2 || true
  exit 1
}
# The value of a top-level number field of the (pretty-printed) JSON.
field() {
  sed -nE "s/^  \"$2\": ([-0-9.e+]+),?$/\1/p" "$1"
}

for mode in listener thread; do
  args=(--uavs 20 --procs 2 --segments 5 --timeout-s 60 --json "$tmp/$mode.json")
  [[ $mode == thread ]] && args+=(--service-thread)
  status=0
  timeout 100 "$ceiling" "${args[@]}" > "$tmp/$mode.out" 2> "$tmp/$mode.err" || status=$?
  cat "$tmp/$mode.out"
  [[ $status -eq 0 ]] || fail "$mode: skylink_dds_ceiling exited with $status"
  [[ -s $tmp/$mode.json ]] || fail "$mode: no JSON written"
  taken=$(field "$tmp/$mode.json" kpis_taken)
  [[ $taken == 100 ]] || fail "$mode: kpis_taken is '$taken', expected 20 x 5 = 100"
  rate=$(field "$tmp/$mode.json" segments_per_s)
  awk -v r="$rate" 'BEGIN { exit !(r > 0) }' || fail "$mode: segments_per_s is '$rate'"
  grep -q "\"mode\": \"$mode\"" "$tmp/$mode.json" || fail "$mode: the JSON names another mode"
  grep -q '"problems": \[\]' "$tmp/$mode.json" || fail "$mode: the JSON lists problems"
done

# Bad options exit 2 and name the option, the value and the range.
status=0
"$ceiling" --uavs 0 > /dev/null 2> "$tmp/bad.err" || status=$?
[[ $status -eq 2 ]] || fail "--uavs 0: exit $status, expected 2"
grep -q -- '--uavs: got 0, allowed \[1, 100000\]' "$tmp/bad.err" || fail "--uavs 0: message"
echo "dds_ceiling smoke: PASS"
