#!/usr/bin/env bash
# Quick start, command 1: installs what is needed, builds, and runs the main job on the
# embedded paper scenario: the coverage and handover maps of the paper's Fig. 2 at 150 m.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/install-deps.sh
bash scripts/build.sh skylink
out=out/map-150m
./build/clients/cli/skylink map --height 150 --out "$out"
echo
echo "Skylink: maps written to $out (coverage.png, cells.png, grid.csv, summary.json):"
cat "$out/summary.json"
