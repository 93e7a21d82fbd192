#!/usr/bin/env bash
# The a3 handover model (docs/model.md Section 10) against speed, altitude and trigger
# settings, and the paper's sweeps of Fig. 3-6 re-run under it (docs/results.md).
#   bash scripts/handover-study.sh                 # both parts
#   bash scripts/handover-study.sh speed           # fixed speeds x altitudes x 3 trigger settings
#   bash scripts/handover-study.sh sweeps          # Fig. 3-6 under a3, timed; Fig. 4 at the fast setting
#   RUNS=3 SWEEP_RUNS=10 bash scripts/handover-study.sh
# RUNS: missions per point of the speed study (default 10); SWEEP_RUNS: runs per value of
# the sweeps (default 100, as the paper's). Only the defaults write docs/figures/; other
# values write out/a3/ alone. Exit codes: 0 done, 2 bad usage, else the failing command's.
set -euo pipefail
cd "$(dirname "$0")/.."
readonly me=handover-study full_runs=10 full_sweep_runs=100
readonly names=(speed sweeps)
skylink=./build/clients/cli/skylink
out=out/a3
figures=docs/figures
runs=${RUNS:-$full_runs}
sweep_runs=${SWEEP_RUNS:-$full_sweep_runs}

die_usage() {
  echo "$me: $*" >&2
  exit 2
}
[[ $runs =~ ^[1-9][0-9]*$ ]] || die_usage "RUNS: got '$runs', allowed a whole number >= 1"
[[ $sweep_runs =~ ^[1-9][0-9]*$ ]] ||
  die_usage "SWEEP_RUNS: got '$sweep_runs', allowed a whole number >= 1"
targets=("$@")
for t in "${targets[@]}"; do
  case "$t" in
  -h | --help)
    sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'
    exit 0
    ;;
  esac
  [[ " ${names[*]} " == *" $t "* ]] || die_usage "unknown part '$t'; parts: ${names[*]}"
done
has() { [ ${#targets[@]} -eq 0 ] || [[ " ${targets[*]} " == *" $1 "* ]]; }

full=0
if ((10#$runs == full_runs && 10#$sweep_runs == full_sweep_runs)); then full=1; fi
publish() {  # <file> <name in docs/figures>
  if ((full)); then
    cp "$1" "$figures/$2"
    echo "  -> $figures/$2"
  fi
}

bash scripts/build.sh skylink
mkdir -p "$out"

# scenario <name> <yaml lines of link.handover>: a scenario overlay; every other key keeps
# its default.
scenario() {
  local file="$out/$1.yaml"
  shift
  {
    echo "link:"
    echo "  handover:"
    for line in "$@"; do echo "    $line"; done
  } >"$file"
  echo "$file"
}

if has speed; then
  # Three trigger settings, from aggressive to conservative (TS 36.331 TTT values).
  declare -A settings=(
    [fast]="time_to_trigger_s: 0.04|a3_offset_dB: 0"
    [default]="time_to_trigger_s: 0.16|a3_offset_dB: 2"
    [slow]="time_to_trigger_s: 0.48|a3_offset_dB: 3"
  )
  speeds=1,2,3,5,7,10,15,20,25,30
  policies="fixed:${speeds//,/,fixed:}"
  for name in fast default slow; do
    IFS='|' read -r -a lines <<<"${settings[$name]}"
    config=$(scenario "speed-$name" "model: a3" "${lines[@]}")
    "$skylink" -q sweep --config "$config" --param uav.altitude_m --values 100,150,300 \
      --policies "$policies" --runs "$runs" --no-plot --out "$out/speed-$name"
    echo "speed study $name: $out/speed-$name/sweep.csv"
  done
  config=$(scenario speed-ideal "model: ideal")
  "$skylink" -q sweep --config "$config" --param uav.altitude_m --values 100,150,300 \
    --policies "$policies" --runs "$runs" --no-plot --out "$out/speed-ideal"
  python3 scripts/handover_study_plot.py "$out" "$out/a3-speed.png"
  publish "$out/a3-speed.png" a3-speed.png
fi

if has sweeps; then
  config=$(scenario sweeps "model: a3")
  start=$(date +%s.%N)
  for spec in "fig3-beta-v beta_v 0,0.5,1,1.5,2,3,4,6" "fig4-beta-h beta_h 0,1,2,3,5,10,15,20" \
    "fig5-beta-d beta_d 0,0.5,1,2,3,5,8,10" "fig6-beta-p beta_p 0,0.5,1,2,5,10,20,40"; do
    read -r name param values <<<"$spec"
    "$skylink" -q sweep --config "$config" --param "$param" --values "$values" \
      --runs "$sweep_runs" --out "$out/$name"
    echo "$name under a3: $out/$name/sweep.csv"
    publish "$out/$name/sweep.png" "a3-$name.png"
  done
  end=$(date +%s.%N)
  echo "the four sweeps under a3 ($sweep_runs runs per value): $(awk "BEGIN { printf \"%.1f\", $end - $start }") s"
  # Fig. 4 again at the fast trigger setting, where the HO rate per second hardly depends on
  # the speed (docs/results.md).
  config=$(scenario fig4-fast "model: a3" "time_to_trigger_s: 0.04" "a3_offset_dB: 0")
  "$skylink" -q sweep --config "$config" --param beta_h --values 0,1,2,3,5,10,15,20 \
    --runs "$sweep_runs" --out "$out/fig4-beta-h-fast"
  echo "fig4-beta-h under a3, fast setting: $out/fig4-beta-h-fast/sweep.csv"
  publish "$out/fig4-beta-h-fast/sweep.png" a3-fig4-beta-h-fast.png
fi
exit 0
