#!/usr/bin/env bash
# e2e_security_fleet: DDS Security changes nothing a fleet computes. The same fleet of 20 UAVs
# flies twice, each time on a fresh skylink-netsvc (lock-step clock) with two skylink-agent
# processes at once (uavs 1-10 with --seed-base 1, uavs 11-20 with --seed-base 11: UAV k flies
# seed k in both runs): first secured (the PKI of scripts/make-pki.sh, identities netsvc and
# agents-fleet), then unsecured. Asserted:
#   - the service and both agents log "security: on" as their identity in the secured run,
#     "security: off" in the other;
#   - both agents exit 0 with every UAV done, and each service counts 20 missions done, none
#     expired or failed, and no command dropped;
#   - every UAV's segments.csv of the secured run equals the unsecured run's byte for byte,
#     and so does its summary.json but for compute_s (the flight's wall time, never equal).
#   bash security_fleet.sh <skylink-netsvc> <skylink-agent>
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=e2e_lib.sh
source "$(dirname "$0")/e2e_lib.sh"
# shellcheck source-path=SCRIPTDIR source=security_lib.sh
source "$(dirname "$0")/security_lib.sh"
e2e_init security_fleet 22 "$1" "$2"
security_init

pki="$E2E_TMP/pki"
security_make_pki "$pki"

# fly_fleet <run> [security flags...]: a fresh service and the two agents at once, to the end.
fly_fleet() {
  local run=$1 svc agent_a agent_b
  shift
  e2e_start_service "netsvc-$run" --summary-period 1 "$@"
  svc=$E2E_LAST_PID
  e2e_start_agent "$run-a" 1-10 --seed-base 1 --policy ucb --timeout-s 30 "$@"
  agent_a=$E2E_LAST_PID
  e2e_start_agent "$run-b" 11-20 --seed-base 11 --policy ucb --timeout-s 30 "$@"
  agent_b=$E2E_LAST_PID
  e2e_expect_exit "$agent_a" 60 0 "the $run agent of uavs 1-10"
  e2e_expect_exit "$agent_b" 60 0 "the $run agent of uavs 11-20"
  e2e_check_outputs "$E2E_TMP/$run-a" 1 10
  e2e_check_outputs "$E2E_TMP/$run-b" 11 20
  e2e_alive "$svc" || e2e_fail "the $run service died while the fleet flew"
  e2e_stop_service "$svc" "netsvc-$run"
  e2e_expect_totals "netsvc-$run" 20 0 0
  e2e_last_summary "netsvc-$run" | grep -qE "$E2E_NO_DROPS" ||
    e2e_fail "the $run service dropped commands: $(e2e_last_summary "netsvc-$run")"
}

started=$SECONDS
fly_fleet secured --security-dir "$pki"
security_expect_on netsvc-secured netsvc
security_expect_on secured-a agents-fleet
security_expect_on secured-b agents-fleet
echo "secured: 20 UAVs done; $(security_log_line netsvc-secured | sed 's/^.*\] //')"

fly_fleet plain
security_expect_off netsvc-plain
security_expect_off plain-a
security_expect_off plain-b
echo "unsecured: 20 UAVs done; $(security_log_line netsvc-plain | sed 's/^.*\] //')"

security_same_flights "$E2E_TMP/secured-a" 1 "$E2E_TMP/plain-a" 1 10 summary
security_same_flights "$E2E_TMP/secured-b" 11 "$E2E_TMP/plain-b" 11 10 summary
echo "every UAV's segments.csv and summary.json (but compute_s) equal in both runs" \
  "($((SECONDS - started)) s)"
