# shellcheck shell=bash
# shellcheck disable=SC2154  # name, poll_s, id, netns_prefix, netns_made: set by the test
# netns_lib.sh: the process and exit helpers of the network-namespace tests (netns_fleet.sh,
# netns_standby.sh); sourced after netns_hosts.sh and ../lib/stop_processes.sh.
#
# The test sets, before it calls any of them: `name` (the test's name, in every message),
# `poll_s` (the polling period of every wait), `id` (its pid, in every namespace's name),
# `tmp` ("" until its temp dir exists), `pids` (the children started, for the cleanup),
# `namespaces` (filled by netns_hosts_make), and for the cleanup `netns_prefix` (the regex of
# its namespaces' prefixes) and `netns_made` (the switch namespace, then the hosts').
#
#   skip <why>, fail <why>               exit 77 / exit 1 with the logs' tails
#   alive <pid>                          the process runs
#   netns_cleanup                        the EXIT trap: stops every child, removes the
#                                        namespaces, keeps the temp dir of a failed run
#   start <log name> <ns> <command...>   a child in the namespace; its pid in `last`
#   wait_log <log name> <regex> <s> <pid>, expect_exit <pid> <s> <code> <what> [<pid> <name>]...,
#   in_namespace <pid> <ns> <what>       bounded waits and checks, each a `fail` when not met

skip() {
  echo "SKIP ($name): needs root and ip netns: $*"
  exit 77
}
fail() {
  echo "FAIL ($name): $*" >&2
  show_logs
  exit 1
}

show_logs() {
  local log
  [[ -n ${tmp:-} ]] || return 0
  for log in "$tmp"/*.log; do
    [[ -e $log ]] || continue
    echo "----- tail of $(basename "$log") -----" >&2
    tail -n 40 "$log" >&2
  done
}

alive() { kill -0 "$1" 2>/dev/null; }

# On exit, whatever the reason: TERM every child (a Discovery Server: INT), KILL what is left
# after 10 s and anything else still in our namespaces, delete the links and the namespaces,
# check that none is left.
netns_cleanup() {
  local rc=$?
  set +e
  trap - EXIT INT TERM
  stop_processes "$name" "$poll_s" "${pids[@]}"
  netns_hosts_remove "$netns_prefix" "$id" "${netns_made[@]}" || rc=1
  if ((rc == 0)) && [[ -n ${NETNS_KEEP:-} ]]; then
    echo "$name: PASS; files kept in $tmp (NETNS_KEEP)"
  elif ((rc == 0)); then
    [[ -n $tmp ]] && rm -rf "$tmp"
    echo "$name: PASS"
  elif ((rc == 77)); then
    [[ -n $tmp ]] && rm -rf "$tmp"
  elif [[ -n $tmp ]]; then
    echo "$name: failed (exit $rc); files kept in $tmp" >&2
  fi
  exit "$rc"
}

# start <log name> <namespace> <command...>: in the namespace, in the background, output in
# $tmp/<log name>.log; `ip netns exec`, `env` and the launcher all exec, so the pid ($last)
# is the program's own.
start() {
  local log="$tmp/$1.log" ns=$2
  shift 2
  ip netns exec "$ns" "$@" >"$log" 2>&1 &
  last=$!
  pids+=("$last")
}

# wait_log <log name> <extended regex> <seconds> <pid>: until a line matches; fails at the
# deadline or when the process ends first.
wait_log() {
  local file="$tmp/$1.log" deadline=$((SECONDS + $3))
  until grep -qE -- "$2" "$file" 2>/dev/null; do
    alive "$4" || grep -qE -- "$2" "$file" || fail "$1 (pid $4) ended before /$2/"
    ((SECONDS < deadline)) || fail "no line /$2/ in $1.log within $3 s"
    sleep "$poll_s"
  done
}

# expect_exit <pid> <seconds> <code> <what> [<pid> <name>]...: the process ends within the
# time, with the code; fails at once if one of the other processes named ends first.
expect_exit() {
  local pid=$1 deadline=$((SECONDS + $2)) code=0 expected=$3 what=$4 i watched=("${@:5}")
  while alive "$pid"; do
    for ((i = 0; i < ${#watched[@]}; i += 2)); do
      alive "${watched[i]}" && continue
      wait "${watched[i]}" && code=0 || code=$?
      fail "${watched[i + 1]} (pid ${watched[i]}) ended with exit $code while $what ran" \
        "$( ((code == 139)) && echo "(SIGSEGV; a Discovery Server of Fast DDS 2.9 crashes on" \
          "TypeObjects of types with a sequence of structs: docs/deploy.md)")"
    done
    ((SECONDS < deadline)) || fail "$what (pid $pid) still running after $2 s"
    sleep "$poll_s"
  done
  wait "$pid" || code=$?
  ((code == expected)) || fail "$what exited $code, expected $expected"
}

# in_namespace <pid> <namespace> <what>: the process runs in that namespace (call it once the
# process has logged something: until `ip netns exec` switched, it runs in the host's).
in_namespace() {
  local actual
  actual=$(ip netns identify "$1" 2>/dev/null || true)
  [[ $actual == "$2" ]] || fail "$3 (pid $1) runs in namespace '$actual', not $2"
}
