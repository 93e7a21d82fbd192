#!/usr/bin/env bash
# e2e_security_owners: with DDS Security, service.uav_id_owners binds uav_ids to certificate
# subjects, read from the registering participant's GUID prefix, not from the name it
# announces. A secured service allocates 1-10 to CN=agents-fleet,O=Skylink and 11-20 to
# CN=stress,O=Skylink. The agents-fleet agent flies 1-10; an agent holding the stress
# certificate that announces the name "CN=agents-fleet,O=Skylink" is refused uav_ids 1-2 with
# REASON_NOT_ALLOCATED naming both subjects (a name decides nothing), and flies its own 11-12.
#   bash security_owners.sh <skylink-netsvc> <skylink-agent>
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=e2e_lib.sh
source "$(dirname "$0")/e2e_lib.sh"
e2e_init security_owners 29 "$1" "$2"

pki="$E2E_TMP/pki"
bash "$(dirname "$0")/../../scripts/make-pki.sh" --out "$pki" >"$E2E_TMP/make-pki.log" 2>&1 ||
  e2e_fail "make-pki.sh failed"
cat >"$E2E_TMP/owners.yaml" <<'YAML'
service:
  uav_id_owners:
    "CN=agents-fleet,O=Skylink": "1-10"
    "CN=stress,O=Skylink": "11-20"
YAML
owner="CN=agents-fleet,O=Skylink"

e2e_start_service netsvc --service-config "$E2E_TMP/owners.yaml" --security-dir "$pki"
svc=$E2E_LAST_PID
grep -q "security: on, identity CN=netsvc,O=Skylink" "$E2E_TMP/netsvc.log" ||
  e2e_fail "the service does not say it runs secured"

e2e_start_agent owner 1-10 --security-dir "$pki" --seed-base 1 --timeout-s 60
e2e_expect_exit "$E2E_LAST_PID" 120 0 "the owner's agent"
grep -qE "uavs=1-10 policy=ucb: done=10 failed=0;" "$E2E_TMP/owner.log" ||
  e2e_fail "the owner's agent does not report done=10 failed=0"

# Another group's certificate, the owner's name: refused, and the reason names both subjects.
e2e_start_agent impostor 1-2 --security-dir "$pki" --security-identity stress \
  --identity "$owner" --seed-base 1 --timeout-s 30
e2e_expect_exit "$E2E_LAST_PID" 60 4 "the agent with another group's certificate"
for id in 1 2; do
  grep -qF "uav=$id: registration rejected reason_code=8 reason=\"uav_id $id is allocated to '$owner', not to 'CN=stress,O=Skylink'" \
    "$E2E_TMP/impostor.log" || e2e_fail "uav $id of the impostor was not refused REASON_NOT_ALLOCATED naming both subjects"
done

# The same certificate on its own ids flies.
e2e_start_agent stress 11-12 --security-dir "$pki" --security-identity stress --seed-base 11 \
  --timeout-s 60
e2e_expect_exit "$E2E_LAST_PID" 60 0 "the stress group's agent on its own ids"

e2e_alive "$svc" || e2e_fail "the service died"
e2e_stop_service "$svc" netsvc
e2e_expect_totals netsvc 12 0 0
