#!/usr/bin/env bash
# The main job: skylink-netsvc and two skylink-agent processes on localhost, on the paper's
# scenario: UAVs 1..N learn with UCB, UAVs N+1..2N fly the random benchmark on the same seeds
# (the same trajectories), then the fleet report compares them (mean PIs, f, a plot).
#   bash scripts/fleet.sh            # N = 100
#   UAVS=20 OUT=out/fleet-20 bash scripts/fleet.sh
# OUT (default out/fleet) holds netsvc.log, ucb/, random/ and report/. A new run replaces
# those and nothing else: an OUT that holds anything more is refused (exit 2), so that a
# mistyped OUT never loses a folder of the user's.
set -euo pipefail
cd "$(dirname "$0")/.."
readonly me=fleet
readonly own=(netsvc.log ucb random report)
build=build
uavs=${UAVS:-100}
out=${OUT:-out/fleet}
# A domain of our own, so that a second run or a test suite on this host does not join it.
domain=${SKYLINK_DOMAIN:-$(( $$ % 200 + 1 ))}

die_usage() {
  echo "$me: $*" >&2
  exit 2
}
[[ $uavs =~ ^[1-9][0-9]*$ ]] || die_usage "UAVS: got '$uavs', allowed a whole number >= 1"
[[ -n $out ]] || die_usage "OUT: got '', allowed a folder"
if [[ -e $out && ! -d $out ]]; then
  die_usage "OUT: got '$out', which is a file; allowed a new folder or a former fleet output"
fi
if [[ -d $out ]]; then
  for entry in "$out"/* "$out"/.[!.]*; do
    [[ -e $entry || -L $entry ]] || continue
    name=${entry##*/}
    [[ " ${own[*]} " == *" $name "* ]] ||
      die_usage "OUT: '$out' holds '$name', so it is no fleet output of this script" \
        "(those hold only ${own[*]}); give another OUT or empty it yourself"
  done
  for name in "${own[@]}"; do rm -rf "${out:?}/$name"; done
fi
mkdir -p "$out"

"$build/services/netsvc/skylink-netsvc" --domain "$domain" > "$out/netsvc.log" 2>&1 &
svc=$!
cleanup() { kill -TERM "$svc" 2>/dev/null || true; wait "$svc" 2>/dev/null || true; }
trap cleanup EXIT

"$build/clients/agent/skylink-agent" --domain "$domain" --uavs "1-$uavs" --seed-base 1 \
  --policy ucb --out "$out/ucb" --timeout-s 900 --progress &
learner=$!
"$build/clients/agent/skylink-agent" --domain "$domain" --uavs "$((uavs + 1))-$((2 * uavs))" \
  --seed-base 1 --policy random --out "$out/random" --timeout-s 900 -q &
benchmark=$!
wait "$learner"
wait "$benchmark"
cleanup
trap - EXIT

"$build/clients/agent/skylink-fleet-report" --learner "$out/ucb" --benchmark "$out/random" \
  --out "$out/report"
