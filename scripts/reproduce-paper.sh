#!/usr/bin/env bash
# Reproduces the paper's figures into out/paper/ and, at full quality, copies the PNGs to
# docs/figures/ (the figures docs/results.md shows).
#   bash scripts/reproduce-paper.sh            # everything
#   bash scripts/reproduce-paper.sh fig2 fig4  # some figures: fig2 fig3 fig4 fig5 fig6 policies
#   RUNS=3 bash scripts/reproduce-paper.sh fig3
# Fig. 2: coverage and serving-cell maps at 50, 100, 150, 300 m.
# Fig. 3-6: sweeps of beta_V, beta_H, beta_D, beta_P (RUNS runs per point, default 100, UCB vs
# random, exact link model on every sample). Fig. 6 is run with two weight sets.
# Only a run with the default RUNS writes docs/figures/: a quicker one (RUNS=3) writes
# out/paper/ alone, so the tracked figures are never replaced by noisier ones.
# Exit codes: 0 done, 2 bad usage (an unknown figure, a bad RUNS), else the failing command's.
set -euo pipefail
cd "$(dirname "$0")/.."
readonly me=reproduce-paper full_runs=100
readonly names=(fig2 fig3 fig4 fig5 fig6 policies)
skylink=./build/clients/cli/skylink
out=out/paper
figures=docs/figures
runs=${RUNS:-$full_runs}

die_usage() {
  echo "$me: $*" >&2
  exit 2
}
[[ $runs =~ ^[1-9][0-9]*$ ]] || die_usage "RUNS: got '$runs', allowed a whole number >= 1"
targets=("$@")
for t in "${targets[@]}"; do
  case "$t" in
  -h | --help)
    sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'
    exit 0
    ;;
  esac
  [[ " ${names[*]} " == *" $t "* ]] || die_usage "unknown figure '$t'; figures: ${names[*]}"
done

to_figures=1
if ((10#$runs != full_runs)); then
  to_figures=0
  echo "$me: RUNS=$runs, not the full $full_runs: writing $out/ only, $figures/ is left as it is"
fi

bash scripts/build.sh skylink
mkdir -p "$out"
if ((to_figures)); then mkdir -p "$figures"; fi

# publish <file> <name in docs/figures>: the copy a full-quality run makes.
publish() {
  if ((to_figures)); then
    cp "$1" "$figures/$2"
    echo "  -> $figures/$2"
  fi
}

sweep() {  # name param values [extra args]
  local name=$1 param=$2 values=$3
  shift 3
  "$skylink" -q sweep --param "$param" --values "$values" --runs "$runs" --exact \
    --out "$out/$name" "$@"
  echo "$name: $out/$name/sweep.csv, $out/$name/sweep.png"
  publish "$out/$name/sweep.png" "$name.png"
}

has() { [ ${#targets[@]} -eq 0 ] || [[ " ${targets[*]} " == *" $1 "* ]]; }

if has fig2; then
  for h in 50 100 150 300; do
    "$skylink" -q map --height "$h" --out "$out/map-${h}m"
    echo "fig2 h=$h m: $(tr -d '\n ' < "$out/map-${h}m/summary.json")"
    publish "$out/map-${h}m/coverage.png" "coverage-${h}m.png"
    publish "$out/map-${h}m/cells.png" "cells-${h}m.png"
  done
fi
has fig3 && sweep fig3-beta-v beta_v 0,0.5,1,1.5,2,3,4,6
has fig4 && sweep fig4-beta-h beta_h 0,1,2,3,5,10,15,20
has fig5 && sweep fig5-beta-d beta_d 0,0.5,1,2,3,5,8,10
has fig6 && sweep fig6-beta-p-equal beta_p 0,0.5,1,2,5,10,20,40
has fig6 && sweep fig6-beta-p-power beta_p 0,0.5,1,2,5,10,20,40 --weights 0.1,0.5,0.2,0.2
has fig6 && sweep fig6-beta-p-time beta_p 0,0.5,1,2,5,10,20,40 --weights 0.7,0.1,0.1,0.1
has policies && sweep policies-beta-v beta_v 1,2 --policies ucb,swucb,ducb,thompson
if ((!to_figures)); then
  echo "$me: RUNS=$runs: the figures are in $out/ only; $figures/ was not touched"
fi
exit 0
