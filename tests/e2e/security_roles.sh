#!/usr/bin/env bash
# e2e_security_roles: under DDS Security a participant with a valid certificate may only do what
# its role's permissions grant, and what an agent may do cannot disturb another agent's UAVs.
# One secured skylink-netsvc; skylink-hostile-peer with the fleet's own identities:
#   - agents-fleet in `forge-kpi` and in `forge-status` exits 5 with "refused:
#     create_datawriter on skylink/link_kpi" / "... on skylink/registration_status" (an agent
#     may not write the service's topics), and `monitor` in `flood` exits 5 with "refused:
#     create_datawriter on skylink/registration" (a monitor writes nothing);
#   - agents-fleet in `steer` (allowed to write speed_command) commands the speed of uav_ids
#     1-10 every 10 ms while a legit secured agent flies exactly those UAVs: its commands do
#     reach the service, which drops them as wrong_writer (summary line wrong_writer > 0), and
#     the agent still completes done=10 with every segments.csv byte for byte that of a
#     reference flight of the same seeds without the peer (uavs 11-20, --seed-base 1, flown
#     before the peer started).
# The service counts 20 missions done, none expired or failed, and stops cleanly.
#   bash security_roles.sh <skylink-netsvc> <skylink-agent> <skylink-hostile-peer>
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=e2e_lib.sh
source "$(dirname "$0")/e2e_lib.sh"
# shellcheck source-path=SCRIPTDIR source=security_lib.sh
source "$(dirname "$0")/security_lib.sh"
e2e_init security_roles 27 "$1" "$2"
security_init
security_peer "${3:-}"

uavs=10
pki="$E2E_TMP/pki"
security_make_pki "$pki"

e2e_start_service netsvc --summary-period 1 --security-dir "$pki"
svc=$E2E_LAST_PID
security_expect_on netsvc netsvc

# expect_refused <log name> <topic> <peer flags...>: the peer exits 5 within 30 s, saying the
# permissions refused its writer on <topic>.
expect_refused() {
  local log=$1 topic=$2
  shift 2
  security_start_peer "$log" --duration-s 60 "$@"
  e2e_expect_exit "$E2E_LAST_PID" 30 5 "the $log peer"
  grep -qxF "skylink-hostile-peer: refused: create_datawriter on $topic" "$E2E_TMP/$log.log" ||
    e2e_fail "the $log peer does not say 'refused: create_datawriter on $topic'"
  echo "$log: exit 5, $(grep -E '^skylink-hostile-peer: refused: ' "$E2E_TMP/$log.log")"
}
expect_refused forge-kpi skylink/link_kpi --mode forge-kpi --security-dir "$pki" \
  --security-identity agents-fleet
expect_refused forge-status skylink/registration_status --mode forge-status \
  --security-dir "$pki" --security-identity agents-fleet
expect_refused flood-monitor skylink/registration --mode flood --first-id 500 --count 5 \
  --security-dir "$pki" --security-identity monitor

# The reference: uavs 11-20 fly seeds 1-10, nobody steering them.
security_fly reference "$((uavs + 1))-$((2 * uavs))" --seed-base 1 --security-dir "$pki"
reference_drops=$(e2e_last_summary netsvc)
[[ $reference_drops == *" wrong_writer=0 "* ]] ||
  e2e_fail "commands dropped as wrong_writer before the peer: $reference_drops"

# The same seeds on uavs 1-10 while the peer commands their speed.
security_start_peer steer --duration-s 120 --mode steer --first-id 1 --count "$uavs" \
  --period-ms 10 --security-dir "$pki" --security-identity agents-fleet
steer=$E2E_LAST_PID
e2e_wait_log "$E2E_TMP/steer.log" '^skylink-hostile-peer: ready ' 30 "$steer"
grep -qE 'ready .*service_command_reader=matched' "$E2E_TMP/steer.log" ||
  e2e_fail "the steer peer's writer did not match the service's command reader"
security_fly steered "1-$uavs" --seed-base 1 --security-dir "$pki"
grep -qE "uavs=1-$uavs policy=ucb: done=$uavs failed=0;" "$E2E_TMP/steered.log" ||
  e2e_fail "the steered agent's log does not report done=$uavs failed=0"
security_same_flights "$E2E_TMP/steered" 1 "$E2E_TMP/reference" "$((uavs + 1))" "$uavs"
echo "steered: $uavs UAVs done, every segments.csv equal to the reference's"
e2e_alive "$steer" || e2e_fail "the steer peer ended before the agent finished"
kill -TERM "$steer"
e2e_expect_exit "$steer" 10 143 "the steer peer after SIGTERM"
sent=$(security_peer_count steer commands_sent)
((${sent:-0} > 0)) || e2e_fail "the steer peer sent no command"
[[ $(security_peer_count steer write_errors) == 0 ]] || e2e_fail "the steer peer's writes failed"

e2e_alive "$svc" || e2e_fail "the service died"
e2e_stop_service "$svc" netsvc
e2e_expect_totals netsvc $((2 * uavs)) 0 0
summary=$(e2e_last_summary netsvc)
[[ $summary =~ \ wrong_writer=([0-9]+)\  ]] || e2e_fail "no wrong_writer count in: $summary"
wrong_writer=${BASH_REMATCH[1]}
((wrong_writer > 0)) ||
  e2e_fail "the service dropped none of the peer's $sent commands as wrong_writer: $summary"
echo "steer peer: commands_sent=$sent; service dropped wrong_writer=$wrong_writer"
