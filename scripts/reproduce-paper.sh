#!/usr/bin/env bash
# Reproduces the paper's figures into out/paper/ and copies the PNGs to docs/figures/.
#   bash scripts/reproduce-paper.sh            # everything
#   bash scripts/reproduce-paper.sh fig2       # one figure: fig2 fig3 fig4 fig5 fig6 policies
# Fig. 2: coverage and serving-cell maps at 50, 100, 150, 300 m.
# Fig. 3-6: sweeps of beta_V, beta_H, beta_D, beta_P (100 runs per point, UCB vs random,
# exact link model on every sample). Fig. 6 is run with two weight sets.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh skylink
skylink=./build/clients/cli/skylink
out=out/paper
figures=docs/figures
runs=${RUNS:-100}
mkdir -p "$out" "$figures"

sweep() {  # name param values [extra args]
  local name=$1 param=$2 values=$3
  shift 3
  "$skylink" -q sweep --param "$param" --values "$values" --runs "$runs" --exact \
    --out "$out/$name" "$@"
  cp "$out/$name/sweep.png" "$figures/$name.png"
  echo "$name: $out/$name/sweep.csv, $figures/$name.png"
}

targets=("$@")
has() { [ ${#targets[@]} -eq 0 ] || [[ " ${targets[*]} " == *" $1 "* ]]; }

if has fig2; then
  for h in 50 100 150 300; do
    "$skylink" -q map --height "$h" --out "$out/map-${h}m"
    cp "$out/map-${h}m/coverage.png" "$figures/coverage-${h}m.png"
    cp "$out/map-${h}m/cells.png" "$figures/cells-${h}m.png"
    echo "fig2 h=$h m: $(tr -d '\n ' < "$out/map-${h}m/summary.json")"
  done
fi
has fig3 && sweep fig3-beta-v beta_v 0,0.5,1,1.5,2,3,4,6
has fig4 && sweep fig4-beta-h beta_h 0,1,2,3,5,10,15,20
has fig5 && sweep fig5-beta-d beta_d 0,0.5,1,2,3,5,8,10
has fig6 && sweep fig6-beta-p-equal beta_p 0,0.5,1,2,5,10,20,40
has fig6 && sweep fig6-beta-p-power beta_p 0,0.5,1,2,5,10,20,40 --weights 0.1,0.5,0.2,0.2
has fig6 && sweep fig6-beta-p-time beta_p 0,0.5,1,2,5,10,20,40 --weights 0.7,0.1,0.1,0.1
has policies && sweep policies-beta-v beta_v 1,2 --policies ucb,swucb,ducb,thompson
exit 0
