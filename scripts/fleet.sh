#!/usr/bin/env bash
# The main job: skylink-netsvc and two skylink-agent processes on localhost, on the paper's
# scenario: UAVs 1..N learn with UCB, UAVs N+1..2N fly the random benchmark on the same seeds
# (the same trajectories), then the fleet report compares them (mean PIs, f, a plot).
#   bash scripts/fleet.sh            # N = 100
#   UAVS=20 bash scripts/fleet.sh
set -euo pipefail
cd "$(dirname "$0")/.."
build=build
uavs=${UAVS:-100}
out=${OUT:-out/fleet}
# A domain of our own, so that a second run or a test suite on this host does not join it.
domain=${SKYLINK_DOMAIN:-$(( $$ % 200 + 1 ))}
rm -rf "$out"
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
