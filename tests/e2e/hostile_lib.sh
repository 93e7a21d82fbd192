# shellcheck shell=bash
# The course of every hostile-peer test (hostile_<case>.sh; sourced, not run): one service
# (lock-step clock), a fleet of 20 UAVs flown without attack as the reference, the same 20
# trajectories flown again by another agent process while skylink-hostile-peer attacks from
# before the fleet registers, then one fresh UAV after the attack. Asserted:
#   - the attacked agent exits 0 and every UAV is done (e2e_check_outputs);
#   - each attacked UAV's segments.csv equals, byte for byte, that of the reference UAV of the
#     same rd_seed (--seed-base 1 on both: UAV 20 + k flies UAV k's trajectory);
#   - the attacked fleet's wall time is at most 3x the reference's (both printed), and never
#     held to less than the reference plus HOSTILE_SLACK_MS: the reference flies in about a
#     second, and on a loaded 2-core machine process start-up and discovery alone vary by
#     more than that;
#   - the peer really attacked (the case's check_attack, on the peer's action counts) and
#     exited 0 after its --duration-s;
#   - a UAV registered after the attack flies, and equals the reference UAV of its seed;
#   - the service stops cleanly. Its peak RSS (VmHWM) is printed.
#
#   source "$(dirname "$0")/hostile_lib.sh"
#   hostile_init <name> <domain offset> <skylink-netsvc> <skylink-agent> <skylink-hostile-peer>
#   check_attack() { hostile_expect_action <kind> <eq|ge|le> <count>; ...; }
#   hostile_case <peer flags...>
# HOSTILE_SERVICE_FLAGS (an array) adds flags to the service's command line,
# HOSTILE_AGENT_FLAGS (an array) to every agent's (e.g. batched delivery).

# shellcheck source-path=SCRIPTDIR source=e2e_lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/e2e_lib.sh"

readonly HOSTILE_FLEET_UAVS=20
readonly HOSTILE_FRESH_ID=41  # after the reference (1-20) and the attacked fleet (21-40)
readonly HOSTILE_SLOWDOWN_MAX=3
readonly HOSTILE_SLACK_MS=1500
HOSTILE_SERVICE_FLAGS=()
HOSTILE_AGENT_FLAGS=()
HOSTILE_WALL_MS=0

hostile_init() {
  e2e_init "$1" "$2" "$3" "$4"
  PEER=${5:-}
  [[ -x $PEER ]] || e2e_fail "skylink-hostile-peer not executable: '$PEER'"
}

# Wall clock in ms (EPOCHREALTIME is "seconds.microseconds").
hostile_now_ms() {
  local us=${EPOCHREALTIME//[.,]/}
  echo $((us / 1000))
}

# hostile_fly <log name> <uav ids> [agent flags...]: an agent process from start to its exit,
# which must be 0 within 60 s; its wall time in HOSTILE_WALL_MS.
hostile_fly() {
  local log=$1 uavs=$2 started_ms
  shift 2
  started_ms=$(hostile_now_ms)
  e2e_start_agent "$log" "$uavs" --seed-base 1 --policy ucb --timeout-s 30 \
    "${HOSTILE_AGENT_FLAGS[@]}" "$@"
  e2e_expect_exit "$E2E_LAST_PID" 60 0 "the agent ($log, uavs $uavs)"
  HOSTILE_WALL_MS=$(($(hostile_now_ms) - started_ms))
}

# hostile_same_flights <dir> <first id> <reference first id> <n>: segments.csv of UAV
# first + k equals the reference's of UAV reference_first + k, for k < n.
hostile_same_flights() {
  local dir=$1 first=$2 ref_first=$3 n=$4 k ours theirs
  for ((k = 0; k < n; ++k)); do
    ours="$dir/uav-$((first + k))/segments.csv"
    theirs="$E2E_TMP/reference/uav-$((ref_first + k))/segments.csv"
    cmp -s "$ours" "$theirs" || {
      diff "$theirs" "$ours" | head -n 6 >&2 || true
      e2e_fail "uav=$((first + k)): segments.csv differs from the reference flight of the same" \
        "seed (uav=$((ref_first + k)))"
    }
  done
}

# hostile_peak_rss <pid>: the process's peak resident set size (VmHWM), e.g. "22584 kB".
hostile_peak_rss() {
  sed -nE 's/^VmHWM:[[:space:]]*//p' "/proc/$1/status"
}

# hostile_action_count <kind>: the count the peer printed for an action kind ("" if none).
hostile_action_count() {
  sed -nE "s/^skylink-hostile-peer: action=$1 count=([0-9]+)\$/\\1/p" "$E2E_TMP/peer.log" |
    tail -n 1
}

# hostile_expect_action <kind> <eq|ge|le> <count>: the peer's count for that action kind is
# equal to, at least or at most <count>.
hostile_expect_action() {
  local count ok=0
  count=$(hostile_action_count "$1")
  [[ -n $count ]] || e2e_fail "the peer printed no count for action=$1"
  case $2 in
    eq) ((count == $3)) && ok=1 ;;
    ge) ((count >= $3)) && ok=1 ;;
    le) ((count <= $3)) && ok=1 ;;
    *) e2e_fail "hostile_expect_action: unknown comparison '$2' (eq, ge or le)" ;;
  esac
  ((ok == 1)) || e2e_fail "the peer's action=$1 count=$count, expected $2 $3"
}

hostile_case() {
  local svc peer ref_ms attacked_ms limit_ms duration_s last="$HOSTILE_FLEET_UAVS"
  e2e_start_service netsvc --summary-period 1 "${HOSTILE_SERVICE_FLAGS[@]}"
  svc=$E2E_LAST_PID

  hostile_fly reference "1-$last"
  ref_ms=$HOSTILE_WALL_MS
  e2e_check_outputs "$E2E_TMP/reference" 1 "$last"
  echo "unattacked: $last UAVs in $ref_ms ms"

  # The attack lasts at least as long as an attacked fleet may take and still pass.
  duration_s=$(((HOSTILE_SLOWDOWN_MAX * ref_ms + 999) / 1000 + 5))
  e2e_start peer "$PEER" --domain "$E2E_DOMAIN" --partition "$E2E_PARTITION" \
    --duration-s "$duration_s" "$@"
  peer=$E2E_LAST_PID
  e2e_wait_log "$E2E_TMP/peer.log" '^skylink-hostile-peer: ready ' 30 "$peer"
  grep -E '^skylink-hostile-peer: ready ' "$E2E_TMP/peer.log"

  hostile_fly attacked "$((last + 1))-$((2 * last))"
  attacked_ms=$HOSTILE_WALL_MS
  limit_ms=$((HOSTILE_SLOWDOWN_MAX * ref_ms))
  ((limit_ms >= ref_ms + HOSTILE_SLACK_MS)) || limit_ms=$((ref_ms + HOSTILE_SLACK_MS))
  echo "attacked: $last UAVs in $attacked_ms ms (unattacked $ref_ms ms, at most" \
    "$limit_ms ms)"
  e2e_check_outputs "$E2E_TMP/attacked" "$((last + 1))" "$((2 * last))"
  hostile_same_flights "$E2E_TMP/attacked" "$((last + 1))" 1 "$last"
  echo "service peak RSS after the attack: $(hostile_peak_rss "$svc")"
  e2e_alive "$peer" || e2e_fail "the peer ended before the attacked fleet finished"
  ((attacked_ms <= limit_ms)) ||
    e2e_fail "the attacked fleet took $attacked_ms ms, more than $limit_ms ms" \
      "(${HOSTILE_SLOWDOWN_MAX}x the unattacked $ref_ms ms, at least +$HOSTILE_SLACK_MS ms)"

  e2e_expect_exit "$peer" $((duration_s + 30)) 0 "the hostile peer"
  grep -E '^skylink-hostile-peer: action=' "$E2E_TMP/peer.log"
  hostile_expect_action write_errors eq 0
  check_attack

  # After the attack: a new UAV (the reference UAV 1's seed) is served as if nothing happened.
  hostile_fly fresh "$HOSTILE_FRESH_ID"
  e2e_check_outputs "$E2E_TMP/fresh" "$HOSTILE_FRESH_ID" "$HOSTILE_FRESH_ID"
  hostile_same_flights "$E2E_TMP/fresh" "$HOSTILE_FRESH_ID" 1 1
  echo "after the attack: uav=$HOSTILE_FRESH_ID flew in $HOSTILE_WALL_MS ms"

  e2e_alive "$svc" || e2e_fail "the service died"
  echo "service peak RSS at the end: $(hostile_peak_rss "$svc")"
  echo "service: $(e2e_last_summary netsvc)"
  e2e_stop_service "$svc" netsvc
}
