#!/usr/bin/env bash
# skylink-fleet-report's bad input exits 2, as in every Skylink program, naming the field, the
# value and the rule: missing folders, weights not summing to 1 (refused as `skylink sweep
# --weights` refuses them, not normalised), a bad command line.
#   bash fleet_report_inputs_test.sh <skylink-fleet-report>
set -euo pipefail
report=$1
tmp=$(mktemp -d -t skylink-fleet-report-inputs.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
fail=0

# expect <exit code> <text the stderr must hold> <args...>
expect() {
  local code=$1 text=$2 got=0
  shift 2
  "$report" "$@" >"$tmp/out" 2>"$tmp/err" || got=$?
  if ((got != code)); then
    echo "FAIL: $* exited $got, expected $code; stderr:" >&2
    cat "$tmp/err" >&2
    fail=1
  elif ! grep -qF -- "$text" "$tmp/err"; then
    echo "FAIL: $*: stderr lacks '$text':" >&2
    cat "$tmp/err" >&2
    fail=1
  else
    echo "ok: exit $code, '$text'"
  fi
}

mkdir -p "$tmp/learner" "$tmp/benchmark"
expect 2 "--learner: got $tmp/none, allowed an existing skylink-agent --out folder" \
  --learner "$tmp/none" --benchmark "$tmp/benchmark" --out "$tmp/r"
expect 2 "--benchmark: got $tmp/none, allowed an existing skylink-agent --out folder" \
  --learner "$tmp/learner" --benchmark "$tmp/none" --out "$tmp/r"
expect 2 "--weights: got sum 4, allowed four weights summing to 1" \
  --learner "$tmp/learner" --benchmark "$tmp/benchmark" --out "$tmp/r" --weights 1,1,1,1
expect 2 "--out is required" --learner "$tmp/learner" --benchmark "$tmp/benchmark"
expect 2 "bogus" --learner "$tmp/learner" --benchmark "$tmp/benchmark" --out "$tmp/r" --bogus
[[ ! -e $tmp/r ]] || { echo "FAIL: bad input wrote $tmp/r" >&2; fail=1; }
exit "$fail"
