#!/usr/bin/env bash
# Quick start, command 2: installs what is needed, builds everything and runs every test.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/install-deps.sh
bash scripts/build.sh
# DDS tests take their domain id from their process id, so tests can run in parallel.
cd build
ctest --output-on-failure -j "$(nproc 2>/dev/null || echo 2)" --timeout 600
