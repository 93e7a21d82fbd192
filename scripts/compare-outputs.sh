#!/usr/bin/env bash
# Byte-for-byte comparison of two builds' outputs on the same seeds: `skylink fly`
# (segments.csv, samples.csv; UCB and random), `skylink sweep` (sweep.csv) and a lock-step
# fleet over DDS (skylink-netsvc + skylink-agent, every UAV's segments.csv). Prints one line per
# file, `same` or `DIFFERS`, and exits 1 if any file differs.
# Two CSVs whose headers differ (a build that added or dropped columns, e.g. the a3 handover
# model's ho_failures,rlf_count,ping_pongs,interruption_s in segments.csv) are compared on
# the columns both have, matched by name; the line then names the columns only one side has.
#   bash scripts/compare-outputs.sh OLD_BUILD_DIR NEW_BUILD_DIR [OUT]   # OUT: out/compare
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 2 ] || {
  echo "usage: $0 BUILD_A BUILD_B [OUT]" >&2
  exit 2
}
build_a=$1 build_b=$2 out=${3:-out/compare}
uavs=${UAVS:-10}
for b in "$build_a" "$build_b"; do
  for p in clients/cli/skylink services/netsvc/skylink-netsvc clients/agent/skylink-agent; do
    [ -x "$b/$p" ] || {
      echo "$0: no $b/$p (build it first)" >&2
      exit 2
    }
  done
done
rm -rf "${out:?}/a" "${out:?}/b"

run_side() {  # side, build
  local side=$1 build=$2 dir="$out/$1" domain=$(( ($$ + ${#1}) % 200 + 1 ))
  [ "$side" = b ] && domain=$(( (domain + 7) % 200 + 1 ))
  mkdir -p "$dir"
  "$build/clients/cli/skylink" -q fly --policy ucb --seed 5 --no-plot --out "$dir/fly-ucb"
  "$build/clients/cli/skylink" -q fly --policy random --seed 9 --no-plot --out "$dir/fly-random"
  "$build/clients/cli/skylink" -q sweep --param beta_h --values 0,1 --runs 4 --no-plot \
    --out "$dir/sweep"
  "$build/services/netsvc/skylink-netsvc" --domain "$domain" > "$dir/netsvc.log" 2>&1 &
  local svc=$!
  "$build/clients/agent/skylink-agent" --domain "$domain" --uavs "1-$uavs" --seed-base 1 \
    --policy ucb --out "$dir/dds" --timeout-s 300 -q || echo "side $side: skylink-agent failed"
  kill -TERM "$svc" 2>/dev/null || true
  wait "$svc" 2>/dev/null || true
}
run_side a "$build_a"
run_side b "$build_b"

# columns <csv>: the header's column names, one a line.
columns() {
  head -n 1 "$1" | tr ',' '\n'
}

# project <csv> <names, comma-separated>: the file with only these columns, in this order.
project() {
  awk -F, -v names="$2" '
    NR == 1 { n = split(names, name, ","); for (i = 1; i <= NF; ++i) at[$i] = i }
    { line = ""; for (j = 1; j <= n; ++j) line = line (j > 1 ? "," : "") $at[name[j]]; print line }
  ' "$1"
}

# same_columns <a.csv> <b.csv> <rel>: 0 if the columns both files have are equal, with a line
# that names the columns only one of them has.
same_columns() {
  local shared only_a only_b
  # (grep finds nothing: status 1, which is no failure here)
  shared=$({ grep -Fxf <(columns "$2") <(columns "$1") || true; } | paste -sd ,)
  only_a=$({ grep -Fvxf <(columns "$2") <(columns "$1") || true; } | paste -sd ,)
  only_b=$({ grep -Fvxf <(columns "$1") <(columns "$2") || true; } | paste -sd ,)
  [ -n "$shared" ] && cmp -s <(project "$1" "$shared") <(project "$2" "$shared") || return 1
  echo "same     $3 (the columns both have; only in A: ${only_a:-none}; only in B: ${only_b:-none})"
}

status=0
while IFS= read -r file; do
  rel=${file#"$out/a/"}
  if cmp -s "$file" "$out/b/$rel"; then
    echo "same     $rel"
  elif [ -f "$out/b/$rel" ] && [ "$(head -n 1 "$file")" != "$(head -n 1 "$out/b/$rel")" ] &&
    same_columns "$file" "$out/b/$rel" "$rel"; then
    :
  else
    echo "DIFFERS  $rel"
    status=1
  fi
done < <(find "$out/a" \( -name segments.csv -o -name samples.csv -o -name sweep.csv \) | sort)
n=$(find "$out/a" \( -name segments.csv -o -name samples.csv -o -name sweep.csv \) | wc -l)
[ "$n" -gt 0 ] || { echo "no output files compared" >&2; exit 1; }
echo "$n files compared"
exit $status
