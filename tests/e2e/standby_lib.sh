# shellcheck shell=bash
# Shared steps of the hot-standby tests (standby_takeover.sh, standby_killed.sh,
# standby_both_killed.sh): sourced after e2e_lib.sh, once e2e_init ran. A primary and a
# standby (skylink-netsvc --standby) serve one shard; an agent flies UAVs 1-50 with kept
# commands; UAVs 51-100, flown afterwards by a reference agent with the same rd_seeds, are
# the undisturbed flights every segments.csv is compared with.

# The realtime clock (KPIs published duration_s * time_scale after the command) makes a
# mission last about 5 wall seconds, so a kill lands mid-flight whatever the load.
# shellcheck disable=SC2034  # used by the scripts that source this file
STANDBY_SERVICE_FLAGS=(--clock realtime --time-scale 0.02 --summary-period 1 --log-level trace
  --resume)

# standby_fly_mid_flight: starts the primary, the standby and the agent of UAVs 1-50
# (commands kept), and waits until every UAV flew segment k, a random one of 1-4, on both
# services, the standby not having taken over. Sets `primary`, `standby` and `agent` (pids)
# and STANDBY_K. --timeout-s: the UAVs hear nothing from a killed service until another one
# answers.
standby_fly_mid_flight() {
  e2e_start_service primary "${STANDBY_SERVICE_FLAGS[@]}"
  primary=$E2E_LAST_PID
  e2e_start_service standby "${STANDBY_SERVICE_FLAGS[@]}" --standby
  standby=$E2E_LAST_PID
  grep -q 'standby: following shard' "$E2E_TMP/standby.log" ||
    e2e_fail "the standby did not say so"
  e2e_start_agent agent 1-50 --seed-base 1 --timeout-s 90 --keep-commands
  agent=$E2E_LAST_PID
  STANDBY_K=$((1 + RANDOM % 4))
  e2e_wait_uavs "$E2E_TMP/primary.log" 1 50 "\\] uav=%d seg=$STANDBY_K: flown " 60 "$agent"
  e2e_wait_uavs "$E2E_TMP/standby.log" 1 50 "\\] uav=%d seg=$STANDBY_K: flown " 10 "$agent"
  if grep -q 'takeover:' "$E2E_TMP/standby.log"; then
    e2e_fail "the standby took over while the primary was alive"
  fi
}

# standby_expect_none_done <log>...: no UAV finished before the kill (else the test proves
# nothing).
standby_expect_none_done() {
  if grep -qE '\] uav=([1-9]|[1-4][0-9]|50): done$' "$@"; then
    e2e_fail "a UAV finished before the kill; the test proves nothing"
  fi
}

# standby_resumes: the agent's fleet.json count of flights a new service took over.
standby_resumes() {
  sed -nE 's/^  "resumes": ([0-9]+),?$/\1/p' "$E2E_TMP/agent/fleet.json"
}

# standby_expect_all_resumed <why>: every UAV went on where it was with a new service, once,
# none from segment 0; the longest wait for a KPI (fleet.json) in STANDBY_GAP_S.
standby_expect_all_resumed() {
  local missing resumes
  missing=$(e2e_missing_uavs "$E2E_TMP/agent.log" 1 50 \
    'uav=%d seg=[0-9]+: a new service accepted the registration; the flight goes on where it is')
  [[ -z $missing ]] || e2e_fail "the agent did not resume uavs $missing"
  if grep -q 'flying the mission again from segment 0' "$E2E_TMP/agent.log"; then
    e2e_fail "the agent restarted a flight from segment 0"
  fi
  resumes=$(standby_resumes)
  [[ $resumes == 50 ]] || e2e_fail "fleet.json: resumes=$resumes, not 50 ($1)"
  STANDBY_GAP_S=$(grep -A 3 '"longest_kpi_gap"' "$E2E_TMP/agent/fleet.json" |
    sed -nE 's/^ *"s": ([0-9.e+-]+),?$/\1/p')
  awk -v g="$STANDBY_GAP_S" 'BEGIN { exit !(g > 0) }' ||
    e2e_fail "fleet.json: longest_kpi_gap.s=$STANDBY_GAP_S"
}

# standby_expect_reference: the reference agent flies UAVs 51-100 (the same rd_seeds)
# undisturbed now, and each of the agent's segments.csv equals its reference's byte for byte.
standby_expect_reference() {
  local reference id
  e2e_start_agent reference 51-100 --seed-base 1 --timeout-s 60 --keep-commands
  reference=$E2E_LAST_PID
  e2e_expect_exit "$reference" 120 0 "the reference agent"
  e2e_check_outputs "$E2E_TMP/reference" 51 100
  for id in $(seq 1 50); do
    cmp -s "$E2E_TMP/agent/uav-$id/segments.csv" "$E2E_TMP/reference/uav-$((id + 50))/segments.csv" ||
      e2e_fail "uav=$id: segments.csv differs from the undisturbed flight (uav=$((id + 50)))"
  done
}
