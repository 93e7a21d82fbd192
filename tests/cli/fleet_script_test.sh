#!/usr/bin/env bash
# scripts/fleet.sh removes only what it made itself: a new OUT is created; a former fleet
# output (netsvc.log, ucb/, random/, report/) gets those replaced; an OUT holding anything
# else, or a file, is refused (exit 2) and left exactly as it was. Run on a copy of the script
# in a scratch tree with stand-ins for the three programs, so no DDS process starts.
#   bash fleet_script_test.sh <scripts/fleet.sh>
set -euo pipefail
script=$1
tmp=$(mktemp -d -t skylink-fleet-script.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
fail=0
failed() {
  echo "FAIL: $*" >&2
  fail=1
}

mkdir -p "$tmp/scripts" "$tmp/build/services/netsvc" "$tmp/build/clients/agent"
cp "$script" "$tmp/scripts/fleet.sh"
# The service runs until SIGTERM; agents and the report write a file into their --out.
cat >"$tmp/build/services/netsvc/skylink-netsvc" <<'STUB'
#!/usr/bin/env bash
trap 'exit 0' TERM
while :; do sleep 0.05; done
STUB
cat >"$tmp/build/clients/agent/skylink-agent" <<'STUB'
#!/usr/bin/env bash
while (($#)); do [[ $1 == --out ]] && out=$2; shift; done
mkdir -p "$out" && echo new > "$out/fleet.json"
STUB
cp "$tmp/build/clients/agent/skylink-agent" "$tmp/build/clients/agent/skylink-fleet-report"
chmod +x "$tmp"/build/*/*/skylink-*

run() {  # run <OUT>: exit code in $code, output in $output
  code=0
  output=$(cd "$tmp" && OUT=$1 UAVS=2 bash scripts/fleet.sh 2>&1) || code=$?
}

run fresh
((code == 0)) || failed "a new OUT: exit $code: $output"
[[ -e $tmp/fresh/ucb/fleet.json && -e $tmp/fresh/report/fleet.json ]] ||
  failed "a new OUT: no ucb/ or report/"

# A former output, with a stale file in ucb/: replaced.
echo stale >"$tmp/fresh/ucb/uav-99"
run fresh
((code == 0)) || failed "a former output: exit $code: $output"
[[ ! -e $tmp/fresh/ucb/uav-99 ]] || failed "a former output's ucb/ was not replaced"

# A folder of the user's: refused, untouched.
mkdir -p "$tmp/home/ucb"
echo keep >"$tmp/home/thesis.tex"
echo keep >"$tmp/home/ucb/notes"
run home
((code == 2)) || failed "a foreign OUT: exit $code, expected 2: $output"
[[ $output == *"holds 'thesis.tex'"* ]] || failed "a foreign OUT: the reason is not named: $output"
[[ $(cat "$tmp/home/thesis.tex") == keep && $(cat "$tmp/home/ucb/notes") == keep ]] ||
  failed "a foreign OUT was changed"

echo keep >"$tmp/afile"
run afile
((code == 2)) || failed "a file as OUT: exit $code, expected 2"
[[ $(cat "$tmp/afile") == keep ]] || failed "a file as OUT was changed"
((fail == 0)) && echo "fleet.sh: PASS"
exit "$fail"
