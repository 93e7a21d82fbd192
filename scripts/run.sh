#!/usr/bin/env bash
# Quick start, command 1: installs what is needed, builds, and runs the main job on the
# embedded paper scenario: skylink-netsvc and a fleet of skylink-agents on localhost, 100 UAVs
# learning their speed with UCB against 100 flying the random benchmark on the same
# trajectories, then the fleet report (mean PIs, the objective f, a plot).
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/install-deps.sh
bash scripts/build.sh skylink-netsvc skylink-agent skylink-fleet-report
bash scripts/fleet.sh
echo
echo "Skylink: fleet outputs in ${OUT:-out/fleet}/ (report/fleet_report.png, ucb/, random/, netsvc.log)"
