#!/usr/bin/env bash
# deploy/launch/skylink-launch.sh agents: without the agents' output folder (skylink-agent
# --out) the launcher refuses with exit 2 and says what to add; with it (after --, or in
# SKYLINK_AGENT_ARGS) it starts the agent. --dry-run, and a stand-in agent program.
#   bash launcher_agents_test.sh <skylink-launch.sh>
set -euo pipefail
launcher=$1
fail=0

# expect <exit code> <text stderr must hold> <env...> -- <launcher args...>
expect() {
  local code=$1 text=$2 got=0 env=() err
  shift 2
  while [[ $1 != -- ]]; do
    env+=("$1")
    shift
  done
  shift
  err=$(env SKYLINK_AGENT_BIN=/bin/true "${env[@]}" bash "$launcher" --dry-run "$@" 2>&1) ||
    got=$?
  if ((got != code)); then
    echo "FAIL: ${env[*]} $* exited $got, expected $code: $err" >&2
    fail=1
  elif [[ $err != *"$text"* ]]; then
    echo "FAIL: ${env[*]} $*: output lacks '$text': $err" >&2
    fail=1
  else
    echo "ok: exit $code: $*"
  fi
}

expect 2 "role agents needs the agents' output folder: add '-- --out DIR'" -- agents --uavs 1-5
expect 2 "needs the agents' output folder" SKYLINK_AGENT_ARGS="--policy ucb" -- \
  agents --uavs 1-5 -- --policy ucb
expect 0 "exec /bin/true --uavs 1-5 --out /tmp/fleet" -- agents --uavs 1-5 -- --out /tmp/fleet
expect 0 "exec /bin/true --uavs 1-5 --out=/tmp/fleet" -- agents --uavs 1-5 -- --out=/tmp/fleet
expect 0 "exec /bin/true --uavs 1-5 --out /tmp/a --policy ucb" \
  SKYLINK_AGENT_ARGS="--out /tmp/a --policy ucb" -- agents --uavs 1-5
expect 0 "exec /bin/true --uavs 1-5 --help" -- agents --uavs 1-5 -- --help
exit "$fail"
