#!/usr/bin/env bash
# e2e_security_refused: under DDS Security a participant without a certificate of the fleet's
# identity CA reads nothing and registers nothing. A secured skylink-netsvc and a secured
# skylink-agent fly 10 UAVs while skylink-hostile-peer joins the domain four times, each
# refused: `listen` (reads link_kpi and registration_status) and `flood` (registers uav_ids
# 500-504), each once without security and once with a foreign PKI (a second make-pki.sh run:
# a well-formed identity, another CA). A fifth peer, `listen` with the fleet's own `monitor`
# identity, is the control: it must hear the KPIs, so the test would see them if they leaked.
# Asserted:
#   - the agent exits 0 with done=10 (and the service counts 10 done, none expired or failed);
#   - the monitor peer hears > 0 KPIs; both refused listeners hear 0 KPIs and 0 statuses;
#   - no refused peer's endpoint matched the service's;
#   - the service, logging every registration (--log-level debug), logs nothing of uav_ids
#     500-504, and both flood peers get no answer;
#   - the service logs "security: refused participant <prefix>" for each of the four refused
#     peers (four distinct prefixes), and not for the monitor.
#   bash security_refused.sh <skylink-netsvc> <skylink-agent> <skylink-hostile-peer>
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=e2e_lib.sh
source "$(dirname "$0")/e2e_lib.sh"
# shellcheck source-path=SCRIPTDIR source=security_lib.sh
source "$(dirname "$0")/security_lib.sh"
e2e_init security_refused 24 "$1" "$2"
security_init
security_peer "${3:-}"

uavs=10
pki="$E2E_TMP/pki"
foreign="$E2E_TMP/foreign-pki"
security_make_pki "$pki"
security_make_pki "$foreign"

e2e_start_service netsvc --summary-period 1 --log-level debug --security-dir "$pki"
svc=$E2E_LAST_PID
security_expect_on netsvc netsvc

# The peers last until they are stopped (SIGTERM, after the fleet): 120 s is only a bound.
declare -A peer_pid
refused_peers=(listen-plain listen-foreign flood-plain flood-foreign)
start_peer() {
  local log=$1
  shift
  security_start_peer "$log" --duration-s 120 "$@"
  peer_pid[$log]=$E2E_LAST_PID
}
start_peer listen-plain --mode listen
start_peer listen-foreign --mode listen --security-dir "$foreign"
start_peer flood-plain --mode flood --first-id 500 --count 5
start_peer flood-foreign --mode flood --first-id 500 --count 5 --security-dir "$foreign"
start_peer listen-monitor --mode listen --security-dir "$pki" --security-identity monitor

# Every peer ready before the fleet: the monitor once it matched the service's writers, each
# refused peer once it waited for a match the whole of its bound (10 s); the flood peers have
# written their registrations by then.
for log in "${refused_peers[@]}" listen-monitor; do
  e2e_wait_log "$E2E_TMP/$log.log" '^skylink-hostile-peer: ready ' 30 "${peer_pid[$log]}"
  grep -E '^skylink-hostile-peer: ready ' "$E2E_TMP/$log.log"
done

e2e_start_agent agent "1-$uavs" --seed-base 1 --policy ucb --timeout-s 30 --security-dir "$pki"
e2e_expect_exit "$E2E_LAST_PID" 60 0 "the agent"
e2e_check_outputs "$E2E_TMP/agent" 1 "$uavs"
grep -qE "uavs=1-$uavs policy=ucb: done=$uavs failed=0;" "$E2E_TMP/agent.log" ||
  e2e_fail "the agent's log does not report done=$uavs failed=0"

for log in "${refused_peers[@]}" listen-monitor; do
  kill -TERM "${peer_pid[$log]}"
  e2e_expect_exit "${peer_pid[$log]}" 10 143 "the $log peer after SIGTERM"
done

for log in listen-plain listen-foreign; do
  kpis=$(security_peer_count "$log" kpis_heard)
  statuses=$(security_peer_count "$log" statuses_heard)
  [[ -n $kpis && -n $statuses ]] || e2e_fail "the $log peer printed no counts"
  ((kpis == 0 && statuses == 0)) ||
    e2e_fail "the $log peer heard kpis=$kpis statuses=$statuses, expected 0 and 0"
  grep -qE 'ready .*service_kpi_writer=not matched service_status_writer=not matched' \
    "$E2E_TMP/$log.log" || e2e_fail "the $log peer matched a writer of the service"
  echo "$log: kpis_heard=0 statuses_heard=0"
done

# The control: a peer with a valid identity matched the service's writers and heard the
# fleet's KPIs, so the refused listeners would have heard them too had they leaked.
grep -qE 'ready .*service_kpi_writer=matched service_status_writer=matched' \
  "$E2E_TMP/listen-monitor.log" || e2e_fail "the monitor peer did not match the service's writers"
kpis=$(security_peer_count listen-monitor kpis_heard)
statuses=$(security_peer_count listen-monitor statuses_heard)
[[ -n $kpis && -n $statuses ]] || e2e_fail "the monitor peer printed no counts"
((kpis > 0)) || e2e_fail "the monitor peer (valid identity) heard no KPI: the test sees nothing"
echo "monitor peer (valid identity): kpis_heard=$kpis statuses_heard=$statuses"

for log in flood-plain flood-foreign; do
  [[ $(security_peer_count "$log" registrations_flooded) == 5 ]] ||
    e2e_fail "the $log peer did not write its 5 registrations"
  [[ $(security_peer_count "$log" statuses_accepted) == 0 ]] ||
    e2e_fail "the $log peer got acceptances"
  grep -qE 'ready .* answered=0 .*service_registration_reader=not matched' "$E2E_TMP/$log.log" ||
    e2e_fail "the $log peer was answered or matched the service's registration reader"
done
# The service logs every registration it takes at debug (the fleet's, e.g. uav=1, prove it).
grep -qE '\] uav=1: registered ' "$E2E_TMP/netsvc.log" ||
  e2e_fail "the service's debug log does not show the fleet's registrations"
if grep -E '(^|[^0-9])uav=50[0-4]([^0-9]|$)' "$E2E_TMP/netsvc.log" | head -n 5 >&2; then
  e2e_fail "the service logged uav_ids of the refused flood peers (above)"
fi
echo "flood peers: no answer, and the service logged nothing of uav_ids 500-504"

refused_prefixes=$(sed -nE 's/.*\] security: refused participant ([0-9a-f.]+) .*/\1/p' \
  "$E2E_TMP/netsvc.log" | sort -u)
for log in "${refused_peers[@]}"; do
  prefix=$(security_peer_prefix "$log")
  [[ -n $prefix ]] || e2e_fail "the $log peer printed no participant prefix"
  grep -qxF "$prefix" <<<"$refused_prefixes" ||
    e2e_fail "the service did not log the $log peer ($prefix) as refused"
done
monitor_prefix=$(security_peer_prefix listen-monitor)
if grep -qxF "$monitor_prefix" <<<"$refused_prefixes"; then
  e2e_fail "the service refused the monitor peer ($monitor_prefix)"
fi
distinct=$(wc -l <<<"$refused_prefixes")
((distinct >= 4)) || e2e_fail "only $distinct distinct refused prefixes, expected 4"
echo "service: refused $distinct distinct participants:"
grep -E '\] security: refused participant ' "$E2E_TMP/netsvc.log"

e2e_alive "$svc" || e2e_fail "the service died"
e2e_stop_service "$svc" netsvc
e2e_expect_totals netsvc "$uavs" 0 0
