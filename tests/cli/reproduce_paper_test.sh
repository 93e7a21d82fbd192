#!/usr/bin/env bash
# scripts/reproduce-paper.sh: an unknown figure or a bad RUNS is refused (exit 2, with the
# valid names) before anything is built; a quick run (RUNS=3) writes out/paper/ only and
# leaves docs/figures/ alone; a full-quality run (the default RUNS) writes both. Run on a copy
# of the script in a scratch tree, with stand-ins for scripts/build.sh and skylink (they
# record their arguments and write placeholder files), so nothing real is built or replaced.
#   bash reproduce_paper_test.sh <scripts/reproduce-paper.sh>
set -euo pipefail
script=$1
tmp=$(mktemp -d -t skylink-reproduce-paper.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
fail=0
failed() {
  echo "FAIL: $*" >&2
  fail=1
}

mkdir -p "$tmp/scripts" "$tmp/build/clients/cli" "$tmp/docs/figures"
cp "$script" "$tmp/scripts/reproduce-paper.sh"
cat >"$tmp/scripts/build.sh" <<'STUB'
echo "build $*" >> "$(dirname "$0")/../calls.log"
STUB
cat >"$tmp/build/clients/cli/skylink" <<'STUB'
#!/usr/bin/env bash
echo "skylink $*" >> calls.log
out=
while (($#)); do [[ $1 == --out ]] && out=$2; shift; done
mkdir -p "$out"
for f in sweep.png coverage.png cells.png; do echo placeholder > "$out/$f"; done
echo '{"points": 1}' > "$out/summary.json"
STUB
chmod +x "$tmp/build/clients/cli/skylink"
echo "tracked" >"$tmp/docs/figures/fig3-beta-v.png"

# run <env...> -- <args...>: the script's exit code in $code, its output in $output.
run() {
  local env=()
  while [[ $1 != -- ]]; do
    env+=("$1")
    shift
  done
  shift
  code=0
  output=$(cd "$tmp" && env "${env[@]}" bash scripts/reproduce-paper.sh "$@" 2>&1) || code=$?
}

run -- fig7
((code == 2)) || failed "fig7: exit $code, expected 2: $output"
[[ $output == *"unknown figure 'fig7'; figures: fig2 fig3 fig4 fig5 fig6 policies"* ]] ||
  failed "fig7: the valid names are not listed: $output"
run -- fig3 fig7
((code == 2)) || failed "fig3 fig7: exit $code, expected 2"
run RUNS=abc -- fig3
((code == 2)) || failed "RUNS=abc: exit $code, expected 2"
[[ $output == *"RUNS: got 'abc'"* ]] || failed "RUNS=abc: not named: $output"
[[ ! -e $tmp/calls.log ]] || failed "bad usage still built or ran: $(cat "$tmp/calls.log")"

run RUNS=3 -- fig3 fig2
((code == 0)) || failed "RUNS=3: exit $code: $output"
[[ $(cat "$tmp/docs/figures/fig3-beta-v.png") == tracked ]] ||
  failed "RUNS=3 replaced docs/figures/fig3-beta-v.png"
[[ $(ls "$tmp/docs/figures") == fig3-beta-v.png ]] ||
  failed "RUNS=3 wrote into docs/figures: $(ls "$tmp/docs/figures")"
[[ -e $tmp/out/paper/fig3-beta-v/sweep.png ]] || failed "RUNS=3 wrote no out/paper/fig3-beta-v"
grep -q -- "--runs 3" "$tmp/calls.log" || failed "RUNS=3 did not reach skylink sweep"
[[ $output == *"docs/figures/ is left as it is"* ]] || failed "RUNS=3 does not say so: $output"

run -- fig3
((code == 0)) || failed "default RUNS: exit $code: $output"
[[ $(cat "$tmp/docs/figures/fig3-beta-v.png") == placeholder ]] ||
  failed "the full-quality run did not write docs/figures/fig3-beta-v.png"
grep -q -- "--runs 100" "$tmp/calls.log" || failed "the default RUNS is not 100"
((fail == 0)) && echo "reproduce-paper: PASS"
exit "$fail"
