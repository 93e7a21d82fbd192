#!/usr/bin/env bash
# e2e_standby_killed: a primary and a standby (skylink-netsvc --standby) serve one shard; an
# agent flies 50 UAVs. The *standby* is SIGKILLed at a random segment. Nothing changes for
# the UAVs, which never heard it (docs/dds.md, "Hot standby"): the agent exits 0 with all 50
# outputs, takes no new acceptance and resumes no flight (no "a new service accepted the
# registration", no "is gone; taking the acceptance", fleet.json resumes 0), and each
# segments.csv equals, byte for byte, an undisturbed flight of the same rd_seed (UAVs 51-100,
# flown afterwards by a reference agent). The primary logs no error, drops no command and
# counts the 100 missions done.
#
# The flags are those of e2e_standby_takeover: the realtime clock (KPIs published
# duration_s * time_scale after the command) makes a mission last about 5 wall seconds, so
# the kill lands mid-flight whatever the load; both services resume, the agents keep their
# commands.
#   bash standby_killed.sh <skylink-netsvc> <skylink-agent>
set -euo pipefail
source "$(dirname "$0")/e2e_lib.sh"
# shellcheck source-path=SCRIPTDIR source=standby_lib.sh
source "$(dirname "$0")/standby_lib.sh"
e2e_init standby_killed 26 "$1" "$2"

standby_fly_mid_flight
kill -KILL "$standby"
e2e_expect_exit "$standby" 10 $((128 + 9)) "the killed standby"
e2e_expect_gone "$standby" "the killed standby"
standby_expect_none_done "$E2E_TMP/primary.log"

e2e_expect_exit "$agent" 120 0 "the agent"
e2e_check_outputs "$E2E_TMP/agent" 1 50
# The UAVs never changed service: no takeover, no resume, no restart.
if grep -m 3 -E 'a new service accepted the registration|is gone; taking the acceptance' \
  "$E2E_TMP/agent.log"; then
  e2e_fail "the agent took another service's acceptance (above) after the standby was killed"
fi
if grep -q 'flying the mission again from segment 0' "$E2E_TMP/agent.log"; then
  e2e_fail "the agent restarted a flight from segment 0"
fi
resumes=$(standby_resumes)
[[ $resumes == 0 ]] || e2e_fail "fleet.json: resumes=$resumes, not 0 (the primary never went)"
e2e_alive "$primary" || e2e_fail "the primary ended while the agent flew"

# The reference: the same 50 rd_seeds, undisturbed (the primary alone).
standby_expect_reference

e2e_stop_service "$primary" primary
e2e_expect_totals primary 100 0 0
e2e_last_summary primary | grep -qE "$E2E_NO_DROPS" ||
  e2e_fail "the primary dropped commands: $(e2e_last_summary primary)"
if grep -E '\] \[(error|critical)\]' "$E2E_TMP/primary.log"; then
  e2e_fail "the primary logged errors (above)"
fi
echo "killed the standby after segment $STANDBY_K; the primary flew all 100 missions, none resumed"
