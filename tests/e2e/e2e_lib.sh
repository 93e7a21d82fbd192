# shellcheck shell=bash
# Shared helpers of the end-to-end tests (sourced, not run): a temp dir of the test's own, a
# pid-derived DDS domain and partition, child processes that never outlive the test, bounded
# waits, and on failure the tail of every log.
#
#   source "$(dirname "$0")/e2e_lib.sh"
#   e2e_init <name> <domain offset> <skylink-netsvc> <skylink-agent>
#
# Every wait polls with a deadline; nothing sleeps to synchronise. E2E_KEEP=1 keeps the temp
# dir of a passing test too.

# shellcheck source-path=SCRIPTDIR source=../lib/stop_processes.sh
source "$(dirname "${BASH_SOURCE[0]}")/../lib/stop_processes.sh"

E2E_CONFIG="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/config/e2e.yaml"
E2E_PIDS=()
E2E_LAST_PID=""
E2E_TMP=""
E2E_POLL_S=0.1
# The end of a service summary that dropped no command, for any reason (service_stats.hpp).
# shellcheck disable=SC2034  # used by the scripts that source this file
E2E_NO_DROPS='dropped unknown=0 done=0 wrong_segment=0 bad_speed=0 wrong_writer=0 '
E2E_NO_DROPS+='shutting_down=0 batch_duplicate=0 batch_bound=0 wrong_batch=0$'

e2e_init() {
  E2E_NAME=$1
  # 1 + pid % 200 (as the DDS tests do) plus the test's offset: at most 232, the largest
  # domain of the default port mapping. The partition keeps even equal domains apart.
  E2E_DOMAIN=$(($$ % 200 + 1 + $2))
  E2E_PARTITION="e2e-$1-$$"
  NETSVC=$3
  AGENT=$4
  [[ -x $NETSVC ]] || { echo "FAIL: skylink-netsvc not executable: $NETSVC" >&2; exit 1; }
  [[ -x $AGENT ]] || { echo "FAIL: skylink-agent not executable: $AGENT" >&2; exit 1; }
  [[ -r $E2E_CONFIG ]] || { echo "FAIL: scenario not readable: $E2E_CONFIG" >&2; exit 1; }
  E2E_TMP=$(mktemp -d -t "skylink-e2e-$1.XXXXXX")
  trap e2e_cleanup EXIT
  trap 'exit 130' INT
  trap 'exit 143' TERM
  echo "$E2E_NAME: domain=$E2E_DOMAIN partition=$E2E_PARTITION dir=$E2E_TMP"
}

e2e_alive() { kill -0 "$1" 2>/dev/null; }

# The tail of every log of the test, for a failure report.
e2e_show_logs() {
  local log
  for log in "$E2E_TMP"/*.log; do
    [[ -e $log ]] || continue
    echo "----- tail of $(basename "$log") -----" >&2
    tail -n 40 "$log" >&2
  done
}

e2e_fail() {
  echo "FAIL ($E2E_NAME): $*" >&2
  e2e_show_logs
  exit 1
}

# On exit, whatever the reason: TERM every child still running, KILL what is left after 10 s,
# reap them all. The temp dir is removed on success and kept (named) on failure.
e2e_cleanup() {
  local rc=$?
  set +e
  trap - EXIT INT TERM
  stop_processes "$E2E_NAME" "$E2E_POLL_S" "${E2E_PIDS[@]}"
  if ((rc == 0)) && [[ -n ${E2E_KEEP:-} ]]; then
    echo "$E2E_NAME: PASS; files kept in $E2E_TMP (E2E_KEEP)"
  elif ((rc == 0)); then
    rm -rf "$E2E_TMP"
    echo "$E2E_NAME: PASS"
  elif [[ -n $E2E_TMP ]]; then
    echo "$E2E_NAME: failed (exit $rc); files kept in $E2E_TMP" >&2
  fi
  exit "$rc"
}

# e2e_start <log name> <command...>: runs the command in the background, its stdout and
# stderr in $E2E_TMP/<log name>.log, and remembers it for the cleanup. Its pid: E2E_LAST_PID.
e2e_start() {
  local log="$E2E_TMP/$1.log"
  shift
  "$@" >"$log" 2>&1 &
  E2E_LAST_PID=$!
  E2E_PIDS+=("$E2E_LAST_PID")
}

# e2e_wait_log <file> <extended regex> <seconds> [pid]: until a line of the file matches;
# fails at the deadline, or at once if the process pid ends first.
e2e_wait_log() {
  local file=$1 pattern=$2 deadline=$((SECONDS + $3)) pid=${4:-}
  until grep -qE -- "$pattern" "$file" 2>/dev/null; do
    if [[ -n $pid ]] && ! e2e_alive "$pid"; then
      grep -qE -- "$pattern" "$file" 2>/dev/null && return 0
      e2e_fail "pid $pid ended before $(basename "$file") showed /$pattern/"
    fi
    ((SECONDS < deadline)) || e2e_fail "no line /$pattern/ in $(basename "$file") within $3 s"
    sleep "$E2E_POLL_S"
  done
}

# e2e_wait_gone <pid> <seconds> <what>: until the process ends, within the deadline, whatever
# its exit code (not reaped: `wait` for it).
e2e_wait_gone() {
  local pid=$1 deadline=$((SECONDS + $2))
  while e2e_alive "$pid"; do
    ((SECONDS < deadline)) || e2e_fail "$3 (pid $pid) still running after $2 s"
    sleep "$E2E_POLL_S"
  done
}

# e2e_expect_exit <pid> <seconds> <exit code> <what>: until the process ends, within the
# deadline, with that exit code.
e2e_expect_exit() {
  local pid=$1 code=0
  e2e_wait_gone "$pid" "$2" "$4"
  wait "$pid" || code=$?
  ((code == $3)) || e2e_fail "$4 exited $code, expected $3"
}

# e2e_expect_gone <pid> <what>: the process is reaped and nothing of it runs any more.
e2e_expect_gone() {
  if e2e_alive "$1" || [[ -d /proc/$1 ]]; then e2e_fail "$2 (pid $1) is still running"; fi
}

# e2e_start_service <log name> [netsvc flags...]: the service on the test's domain and
# partition with the test scenario; returns once it logged `ready: domain=N`. E2E_LAST_PID.
e2e_start_service() {
  local log=$1
  shift
  e2e_start "$log" "$NETSVC" --config "$E2E_CONFIG" --domain "$E2E_DOMAIN" \
    --partition "$E2E_PARTITION" "$@"
  e2e_wait_log "$E2E_TMP/$log.log" "ready: domain=$E2E_DOMAIN " 30 "$E2E_LAST_PID"
}

# e2e_start_agent <log name> <uav ids> [agent flags...]: an agent process on the test's
# domain and partition with the test scenario, writing to $E2E_TMP/<log name>. E2E_LAST_PID.
e2e_start_agent() {
  local log=$1 uavs=$2
  shift 2
  e2e_start "$log" "$AGENT" --config "$E2E_CONFIG" --domain "$E2E_DOMAIN" \
    --partition "$E2E_PARTITION" --uavs "$uavs" --out "$E2E_TMP/$log" "$@"
}

# e2e_stop_service <pid> <log name>: SIGTERM; the service must exit 0 within 30 s.
e2e_stop_service() {
  e2e_alive "$1" || e2e_fail "the service ($2, pid $1) is not running before SIGTERM"
  kill -TERM "$1"
  e2e_expect_exit "$1" 30 0 "the service ($2) after SIGTERM"
  e2e_wait_log "$E2E_TMP/$2.log" "finalized: DDS entities deleted" 1
}

# The scenario's segment count, read from the test scenario.
e2e_segments() {
  sed -nE 's/^  segments: *([0-9]+).*/\1/p' "$E2E_CONFIG"
}

# e2e_check_outputs <out dir> <first id> <last id>: the agent's folder holds exactly the UAVs
# first..last, each with a summary.json of every segment and a segments.csv of one row per
# segment (0, 1, ... in order), and fleet.json counts them all done.
e2e_check_outputs() {
  local dir=$1 first=$2 last=$3 id n segments expected_rows
  segments=$(e2e_segments)
  [[ -n $segments ]] || e2e_fail "cannot read mission.segments from $E2E_CONFIG"
  n=$((last - first + 1))
  [[ -d $dir ]] || e2e_fail "no output folder $dir"
  local folders
  folders=$(find "$dir" -maxdepth 1 -type d -name 'uav-*' | wc -l)
  ((folders == n)) || e2e_fail "$dir holds $folders uav-* folders, expected $n"
  expected_rows=$(seq 0 $((segments - 1)))
  for ((id = first; id <= last; ++id)); do
    local summary="$dir/uav-$id/summary.json" csv="$dir/uav-$id/segments.csv"
    [[ -s $summary ]] || e2e_fail "missing $summary"
    [[ -s $csv ]] || e2e_fail "missing $csv"
    grep -qE "^  \"segments\": $segments,?\$" "$summary" ||
      e2e_fail "$summary does not say segments=$segments: $(grep segments "$summary")"
    head -n 1 "$csv" | grep -q '^segment,arm,' || e2e_fail "$csv: unexpected header"
    [[ $(tail -n +2 "$csv" | cut -d, -f1) == "$expected_rows" ]] ||
      e2e_fail "$csv: segment column is not 0..$((segments - 1))"
  done
  grep -qE "^  \"done\": $n,\$" "$dir/fleet.json" || e2e_fail "$dir/fleet.json: done is not $n"
  grep -qE "^  \"failed\": 0,\$" "$dir/fleet.json" || e2e_fail "$dir/fleet.json: failed is not 0"
  [[ $(tail -n +2 "$dir/fleet.csv" | cut -d, -f4 | sort -u) == "done" ]] ||
    e2e_fail "$dir/fleet.csv: not every UAV is done"
}

# e2e_last_summary <log name>: the service's last summary line (deactivate logs one last).
e2e_last_summary() {
  grep -E '\] summary: uavs ' "$E2E_TMP/$1.log" | tail -n 1
}

# e2e_expect_totals <log name> <done> <expired> <failed>: the last summary's missions since
# start (call it after the service stopped: deactivate logs the final summary).
e2e_expect_totals() {
  local line
  line=$(e2e_last_summary "$1")
  [[ -n $line ]] || e2e_fail "no summary line in $1.log"
  [[ $line == *"(since start: done=$2 expired=$3 failed=$4)"* ]] ||
    e2e_fail "$1.log: expected since start done=$2 expired=$3 failed=$4, got: $line"
}

# e2e_missing_uavs <file> <first> <last> <format with %d>: the ids among first..last that have
# no line matching the regex printf(format, id).
e2e_missing_uavs() {
  local file=$1 first=$2 last=$3 format=$4 id missing=()
  for ((id = first; id <= last; ++id)); do
    # shellcheck disable=SC2059
    grep -qE -- "$(printf "$format" "$id")" "$file" || missing+=("$id")
  done
  echo "${missing[*]}"
}

# e2e_wait_uavs <file> <first> <last> <format> <seconds> [pid]: until every UAV has its line.
e2e_wait_uavs() {
  local file=$1 first=$2 last=$3 format=$4 deadline=$((SECONDS + $5)) pid=${6:-} missing
  while :; do
    missing=$(e2e_missing_uavs "$file" "$first" "$last" "$format")
    [[ -z $missing ]] && return 0
    if [[ -n $pid ]] && ! e2e_alive "$pid"; then
      missing=$(e2e_missing_uavs "$file" "$first" "$last" "$format")
      [[ -z $missing ]] && return 0
      e2e_fail "pid $pid ended; $(basename "$file") has no /$format/ for uavs $missing"
    fi
    ((SECONDS < deadline)) ||
      e2e_fail "$(basename "$file"): no /$format/ within $5 s for uavs $missing"
    sleep "$E2E_POLL_S"
  done
}
