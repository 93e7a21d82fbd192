# shellcheck shell=bash
# stop_processes <name> <poll_s> [--signal SIG] <pid>...: sends SIG (default TERM) to every pid
# still running, gives them all 10 s together to end, then SIGKILLs what is left (named on
# stderr, after <name>) and reaps each one. Sourced by the e2e tests, the netns test and
# scripts/stress-shards.sh for their exit traps; safe under `set -e`, always returns 0. Its
# locals are prefixed: callers keep readonly names such as poll_s.
stop_processes() {
  local sp_name=$1 sp_poll_s=$2 sp_signal=TERM sp_pid sp_left sp_deadline=$((SECONDS + 10))
  shift 2
  if [[ ${1:-} == --signal ]]; then
    sp_signal=$2
    shift 2
  fi
  for sp_pid in "$@"; do
    if kill -0 "$sp_pid" 2>/dev/null; then kill "-$sp_signal" "$sp_pid" 2>/dev/null || true; fi
  done
  while :; do
    sp_left=0
    for sp_pid in "$@"; do
      if kill -0 "$sp_pid" 2>/dev/null; then sp_left=1; fi
    done
    ((sp_left == 0 || SECONDS >= sp_deadline)) && break
    sleep "$sp_poll_s"
  done
  for sp_pid in "$@"; do
    if kill -0 "$sp_pid" 2>/dev/null; then
      echo "$sp_name: pid $sp_pid ignored SIG$sp_signal for 10 s; SIGKILL" >&2
      kill -KILL "$sp_pid" 2>/dev/null || true
    fi
    wait "$sp_pid" 2>/dev/null || true
  done
  return 0
}
