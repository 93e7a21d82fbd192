#!/usr/bin/env bash
# e2e_security_wire: under DDS Security no Skylink sample crosses the wire in plaintext.
# skylink-netsvc and one skylink-agent with 5 UAVs fly the whole mission twice, both --udp-only
# (no shared memory: every byte goes over loopback), while skylink-udp-capture records the UDP
# payloads sent to the ports of the test's domain: first unsecured, then with the PKI of
# scripts/make-pki.sh (governance: every Skylink topic's payload encrypted). The needles are
# the KPI values each run's agent received, the energy_J and mean_sinr_dB of every segment of
# every UAV as its segments.csv gives them (the shortest text that reads back to the same
# double, i.e. the exact LinkKpi field), as the 8 little-endian bytes CDR sends. Each one must
# be in the unsecured capture (the capture sees the KPI traffic) and none in the secured one,
# which must still hold the traffic of a fleet that completed (agent exit 0, every UAV done).
# Skips (exit 77) when the capture lacks the privilege to open a packet socket (CAP_NET_RAW).
#   bash security_wire.sh <skylink-netsvc> <skylink-agent> <skylink-udp-capture>
set -euo pipefail

capture_tool=$3
[[ -x $capture_tool ]] || {
  echo "FAIL: skylink-udp-capture not executable: $capture_tool" >&2
  exit 1
}
probe=0
"$capture_tool" --out /dev/null --seconds 0 >/dev/null 2>&1 || probe=$?
if ((probe == 77)); then
  echo "SKIP: skylink-udp-capture cannot open a packet socket (needs CAP_NET_RAW)"
  exit 77
fi
((probe == 0)) || {
  echo "FAIL: skylink-udp-capture --seconds 0 exited $probe" >&2
  exit 1
}

# shellcheck source-path=SCRIPTDIR source=e2e_lib.sh
source "$(dirname "$0")/e2e_lib.sh"
e2e_init security_wire 30 "$1" "$2"
make_pki="$(cd "$(dirname "$0")/../.." && pwd)/scripts/make-pki.sh"

uavs=5
# Trajectories no other test flies: a concurrent test on the same domain (equal pid-derived
# domains) may add its datagrams to the capture, never these values.
seed_base=804571
# The ports of the test's domain in the default port mapping: 7400 + 250 * domain, 250 wide.
port_min=$((7400 + 250 * E2E_DOMAIN))
port_max=$((port_min + 249))
segments=$(e2e_segments)
[[ -n $segments ]] || e2e_fail "cannot read mission.segments from $E2E_CONFIG"

# Security flags of the next fly (empty: unsecured).
svc_security=()
agent_security=()

# fly <run>: the capture into $E2E_TMP/<run>.udp, the service and the agent to the mission's
# end, the service stopped, then the capture; every UAV done.
fly() {
  local run=$1 capture svc
  e2e_start "capture-$run" "$capture_tool" --out "$E2E_TMP/$run.udp" \
    --port-min "$port_min" --port-max "$port_max"
  capture=$E2E_LAST_PID
  e2e_wait_log "$E2E_TMP/capture-$run.log" '^capturing on lo ' 10 "$capture"
  e2e_start_service "netsvc-$run" --udp-only "${svc_security[@]}"
  svc=$E2E_LAST_PID
  e2e_start_agent "agent-$run" "1-$uavs" --seed-base "$seed_base" --policy ucb --timeout-s 30 \
    --udp-only "${agent_security[@]}"
  e2e_expect_exit "$E2E_LAST_PID" 60 0 "the $run agent"
  e2e_check_outputs "$E2E_TMP/agent-$run" 1 "$uavs"
  e2e_alive "$svc" || e2e_fail "the $run service died while the agent flew"
  e2e_stop_service "$svc" "netsvc-$run"
  e2e_expect_totals "netsvc-$run" "$uavs" 0 0
  kill -TERM "$capture"
  e2e_expect_exit "$capture" 10 0 "the $run capture after SIGTERM"
  e2e_wait_log "$E2E_TMP/capture-$run.log" '^captured [0-9]+ datagrams, [0-9]+ bytes' 1
  echo "$run: $(grep -E '^captured ' "$E2E_TMP/capture-$run.log")"
}

# captured_datagrams <run>: N of the capture's "captured N datagrams" line.
captured_datagrams() {
  sed -nE 's/^captured ([0-9]+) datagrams.*/\1/p' "$E2E_TMP/capture-$1.log"
}

# needles <run>: "<value> <hex>" lines, the distinct energy_J and mean_sinr_dB values of the
# run's segments.csv files with at least 12 digits (no round number that could be in any
# datagram), each with its little-endian bytes in hex.
needles() {
  local dir="$E2E_TMP/agent-$1" values=()
  mapfile -t values < <(awk -F, '
      FNR == 1 { for (i = 1; i <= NF; ++i) column[$i] = i; next }
      { print $column["energy_J"]; print $column["mean_sinr_dB"] }' "$dir"/uav-*/segments.csv |
    awk '{ digits = $0; gsub(/[^0-9]/, "", digits); if (length(digits) >= 12) print }' |
    sort -u)
  ((${#values[@]} >= uavs * segments)) ||
    e2e_fail "$dir: only ${#values[@]} distinctive energy_J/mean_sinr_dB values"
  "$capture_tool" --hex-double "${values[@]}" >"$E2E_TMP/$1.hex" ||
    e2e_fail "skylink-udp-capture --hex-double failed"
  paste -d ' ' <(printf '%s\n' "${values[@]}") "$E2E_TMP/$1.hex"
}

# found <run> <needles file>: "<value> <hex> <datagrams holding it>" for every needle.
found() {
  local hexes
  hexes=$(cut -d ' ' -f 2 "$2" | paste -sd ,)
  "$capture_tool" --find "$hexes" "$E2E_TMP/$1.udp" >"$E2E_TMP/$1.counts" ||
    e2e_fail "skylink-udp-capture --find failed on $1.udp"
  paste -d ' ' <(cut -d ' ' -f 1 "$2") "$E2E_TMP/$1.counts"
}

# Unsecured: every needle is on the wire, so the capture does see the KPI samples.
fly plain
needles plain >"$E2E_TMP/plain.needles"
found plain "$E2E_TMP/plain.needles" >"$E2E_TMP/plain.found"
missing=$(awk '$3 !~ /^[1-9][0-9]*$/' "$E2E_TMP/plain.found")
[[ -z $missing ]] || e2e_fail "$(wc -l <<<"$missing") KPI values the agent received are not" \
  "in the unsecured capture, e.g. (value hex datagrams):"$'\n'"$(head -n 5 <<<"$missing")"
echo "plain: all $(wc -l <"$E2E_TMP/plain.found") KPI values found in the capture"

# Secured: the same fleet with the PKI; none of its own KPI values is on the wire.
pki="$E2E_TMP/pki"
bash "$make_pki" --out "$pki" >"$E2E_TMP/make-pki.log" 2>&1 || e2e_fail "make-pki.sh failed"
svc_security=(--security-dir "$pki")
agent_security=(--security-dir "$pki" --security-identity agents-fleet)
fly secured
datagrams=$(captured_datagrams secured)
((datagrams >= uavs * segments)) ||
  e2e_fail "the secured capture holds $datagrams datagrams, expected at least $((uavs * segments))"
needles secured >"$E2E_TMP/secured.needles"
found secured "$E2E_TMP/secured.needles" >"$E2E_TMP/secured.found"
leaked=$(awk '$3 != "0"' "$E2E_TMP/secured.found")
[[ -z $leaked ]] || e2e_fail "$(wc -l <<<"$leaked") KPI values in plaintext in the secured" \
  "capture, e.g. (value hex datagrams):"$'\n'"$(head -n 5 <<<"$leaked")"
echo "secured: none of $(wc -l <"$E2E_TMP/secured.found") KPI values in $datagrams datagrams"
