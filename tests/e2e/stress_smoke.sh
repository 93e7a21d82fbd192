#!/usr/bin/env bash
# e2e_stress_smoke: skylink-stress with 60 UAVs over 2 agent processes plus 10 % faulty ones,
# registrations spread over 2 s (live writes after discovery: a dynamic-memory registration
# reader of Fast DDS 2.9 lost those), 10 segments each. Passes when skylink-stress's verdict
# is PASS and its report says what the fleet did.
#   bash stress_smoke.sh <skylink-stress> <skylink-netsvc> <scenario.yaml>
set -euo pipefail
stress=$1 netsvc=$2 config=$3
tmp=$(mktemp -d -t skylink-stress-smoke.XXXXXX)
trap 'rm -rf "$tmp"' EXIT

status=0
timeout 240 "$stress" --uavs 60 --procs 2 --faulty-pct 10 --ramp-s 2 --max-segments 10 \
  --command-deadline 2 --config "$config" --service "$netsvc" --out "$tmp/out" \
  > "$tmp/stdout.txt" 2> "$tmp/stderr.txt" || status=$?
cat "$tmp/stdout.txt"
fail() {
  echo "FAIL: $*" >&2
  tail -n 20 "$tmp/stderr.txt" "$tmp"/out/*.log >&2 || true
  exit 1
}
[[ $status -eq 0 ]] || fail "skylink-stress exited with $status"
grep -q 'verdict        PASS' "$tmp/stdout.txt" || fail "no PASS verdict"
# 54 healthy UAVs x 10 segments, and the 6 faulty ones: 2 dying expired, 4 done.
grep -qE 'registrations  accepted 60  rejected 0  unanswered 0' "$tmp/stdout.txt" ||
  fail "not every registration was accepted"
grep -qE 'missions       done 54  expired 0 .*\(faulty: 4 done, 2 expired\)' "$tmp/stdout.txt" ||
  fail "missions did not end as expected"
grep -qE 'KPIs           segments 540  lost 0  duplicated 0  out of order 0' "$tmp/stdout.txt" ||
  fail "KPI counts are not 540 / 0 / 0 / 0"
grep -qE 'bad_speed=[1-9]' "$tmp/stdout.txt" || fail "the service dropped no lying command"
# The service's own figures, scraped from its /metrics, against what the agents counted: the
# same 60 registrations, 54 + 4 missions done and the 2 dying ones expired; a KPI for every
# accepted command, and the commands not accepted are the dropped ones.
says=$(grep -E '^  service says ' "$tmp/stdout.txt") || fail "no figures from the service's /metrics"
[[ $says =~ registrations\ accepted\ 60\ \ missions\ done\ 58\ \ expired\ 2\ \ KPIs\ ([0-9]+)\ \ commands\ ([0-9]+)\ of\ ([0-9]+)\ accepted ]] ||
  fail "the service's /metrics disagree with the agents: $says"
kpis=${BASH_REMATCH[1]} accepted=${BASH_REMATCH[2]} received=${BASH_REMATCH[3]}
((kpis == accepted)) || fail "/metrics: $kpis KPIs published for $accepted commands accepted"
drops=0
for n in $(grep -E '^  service drops ' "$tmp/stdout.txt" | grep -oE '=[0-9]+' | tr -d =); do
  drops=$((drops + n))
done
((received - accepted == drops)) || fail "/metrics: $received - $accepted commands, $drops dropped"
for f in stress.json summary.txt timeline.csv; do
  [[ -s "$tmp/out/$f" ]] || fail "$f missing"
done
echo "stress smoke: PASS"
