#!/usr/bin/env bash
# netns_fleet: Skylink over three "hosts" that share nothing but a network. Four network
# namespaces of this test's own:
#
#   sk-ds-<pid>      10.<a>.<b>.1  fast-discovery-server (Discovery Server, id 0); idle when secured
#   sk-svc-<pid>     10.<a>.<b>.2  two skylink-netsvc shards, --shard 1-20 and --shard 21-40
#   sk-agents-<pid>  10.<a>.<b>.3  one skylink-agent, --uavs 1-40
#   sk-sw-<pid>      the "switch": a bridge holding the other end of each host's veth
#
# Every program is started through deploy/launch/skylink-launch.sh with --udp-only, so the
# only way between them is UDP through the bridge. The host's own network is not touched:
# every link is created inside the namespaces. The scenario is the e2e one
# (tests/e2e/config/e2e.yaml: 40 segments of 50 m, no radio map). Two modes:
#
#   discovery-server (default)  the shards and the agent get --discovery 10.<a>.<b>.1:<port>
#       (ROS_DISCOVERY_SERVER) and find each other through the Discovery Server.
#   secured  DDS Security: a PKI of scripts/make-pki.sh in the temp dir, the shards started
#       with --security-dir (identity netsvc), the agent with --security-dir (identity
#       agents-fleet), no --discovery: they find each other by simple discovery, multicast
#       over the bridge. No Discovery Server runs (its host stays, idle): Fast DDS 2.9 derives
#       a secured participant's GUID prefix from its certificate, so the server's well-known
#       prefix is never found and it cannot relay secured discovery (secured Discovery Servers
#       came with Fast DDS 2.10); the launcher and every Skylink program refuse the two together.
#       Multicast crosses the bridge as it is, with no multicast route in the namespaces: Fast
#       DDS joins 239.255.0.1 and sends to it on each interface, and the bridge (IGMP
#       snooping) forwards it to the ports that joined.
#
# Checks, both modes: each process runs in its namespace; the launcher started the agent with
# --udp-only (and ROS_DISCOVERY_SERVER, or none and --security-dir); the agent exits 0 with 40
# UAV summaries; shard A's log registers exactly uavs 1-20, once each, and shard B's exactly
# 21-40 (every UAV served once, by the right shard); each shard counts its 20 missions done,
# logs no error and exits 0 on SIGTERM (the Discovery Server on SIGINT). Secured mode also:
# each shard's log shows "security: on, identity CN=netsvc,O=Skylink" and the agent's
# "security: on, identity CN=agents-fleet,O=Skylink"; the launcher refuses --security-dir with
# --discovery (exit 2, a dry run) and accepts --security-dir alone (exit 0, a dry run).
# Skips (exit 77) when not root or when the namespaces or links cannot be made. Every wait
# is bounded; the trap stops every process and deletes every namespace and link; logs are
# printed on failure (NETNS_KEEP=1 keeps the temp dir of a passing run too).
#   bash netns_fleet.sh <skylink-netsvc> <skylink-agent> [discovery-server|secured]
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
launcher="$here/../../deploy/launch/skylink-launch.sh"
# shellcheck source-path=SCRIPTDIR source=netns_hosts.sh
source "$here/netns_hosts.sh"
# shellcheck source-path=SCRIPTDIR source=../lib/stop_processes.sh
source "$here/../lib/stop_processes.sh"
# shellcheck source-path=SCRIPTDIR source=netns_lib.sh
source "$here/netns_lib.sh"
make_pki="$here/../../scripts/make-pki.sh"
scenario="$here/../e2e/config/e2e.yaml"
usage="usage: bash netns_fleet.sh <skylink-netsvc> <skylink-agent> [discovery-server|secured]"
(($# == 2 || $# == 3)) || { echo "$usage" >&2; exit 2; }
mode=${3:-discovery-server}
case "$mode" in
discovery-server) name=netns_fleet ;;
secured) name=netns_fleet_secured ;;
*) echo "netns_fleet: unknown mode '$mode'; $usage" >&2; exit 2 ;;
esac
readonly name mode poll_s=0.1 port=11811 segments=40

netsvc=$1
agent=$2
[[ -x $netsvc ]] || fail "skylink-netsvc not executable: $netsvc"
[[ -x $agent ]] || fail "skylink-agent not executable: $agent"
[[ -r $launcher && -r $scenario ]] || fail "launcher or scenario missing: $launcher $scenario"
(($(id -u) == 0)) || skip "not root (uid $(id -u))"
command -v ip >/dev/null || skip "no ip command (Debian package iproute2)"
if [[ $mode == secured ]]; then
  [[ -r $make_pki ]] || fail "scripts/make-pki.sh missing: $make_pki"
  command -v openssl >/dev/null || fail "no openssl (needed by scripts/make-pki.sh)"
else
  command -v fast-discovery-server >/dev/null ||
    fail "no fast-discovery-server (Debian package fastdds-tools)"
fi
# The test gives every connection option itself: none may come from the environment (the
# launcher reads SKYLINK_DISCOVERY and SKYLINK_SECURITY_*; the programs ROS_DISCOVERY_SERVER).
unset ROS_DISCOVERY_SERVER SKYLINK_DISCOVERY SKYLINK_SECURITY_DIR SKYLINK_SECURITY_IDENTITY

id=$$
ns_ds=sk-ds-$id
ns_svc=sk-svc-$id
ns_agents=sk-agents-$id
ns_sw=sk-sw-$id
# 10.a.b.0/24 from the pid: a in 64-191, b in 0-255. The namespaces are isolated, so it
# cannot clash with a real network; differing per run keeps two runs' logs apart.
net="10.$((64 + (id >> 8) % 128)).$((id % 256))"
ds_ip=$net.1
namespaces=()
pids=()
tmp=""

netns_prefix="sk-(ds|svc|agents|sw)"
netns_made=("$ns_sw" "$ns_ds" "$ns_svc" "$ns_agents")
trap netns_cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# --- the network ---------------------------------------------------------------------------
# ds at .1, svc at .2, agents at .3: the order of the hosts. A host that does not allow it
# (no namespaces, veth or bridge support) is a skip, not a failure of Skylink.
netns_hosts_make skip "$ns_sw" "$net" "$ns_ds" "$ns_svc" "$ns_agents"
tmp=$(mktemp -d -t "skylink-$name.XXXXXX")
echo "$name: namespaces ${namespaces[*]} net=$net.0/24 dir=$tmp"

# expect_launcher_exit <code> <what> <launcher args...>: a dry run of the launcher exits so.
expect_launcher_exit() {
  local expected=$1 what=$2 code=0 out
  shift 2
  out=$(bash "$launcher" --dry-run "$@" 2>&1) || code=$?
  ((code == expected)) || fail "the launcher exited $code, expected $expected, $what: $out"
}

if [[ $mode == secured ]]; then
  pki="$tmp/pki"
  bash "$make_pki" --out "$pki" >"$tmp/make-pki.log" 2>&1 ||
    fail "make-pki.sh --out $pki failed"
  expect_launcher_exit 2 "for --security-dir with --discovery" agents --uavs 1 \
    --discovery "$ds_ip:$port" --security-dir "$pki" -- --out "$tmp/refused"
  expect_launcher_exit 0 "for --security-dir alone" agents --uavs 1 --security-dir "$pki" \
    -- --out "$tmp/accepted"
fi

started=$SECONDS
# connect: how the shards and the agent find each other; watched: the processes that must
# outlive the agent.
watched=()
if [[ $mode == secured ]]; then
  connect=(--security-dir "$pki")
else
  discovery="$ds_ip:$port"
  start discovery "$ns_ds" bash "$launcher" discovery --ip "$ds_ip" --port "$port"
  ds=$last
  wait_log discovery '### Server is running ###' 10 "$ds"
  in_namespace "$ds" "$ns_ds" "the discovery server"
  watched+=("$ds" "the discovery server")
  connect=(--discovery "$discovery")
fi

# debug: the registry logs "uav=N: registered"; no periodic summary (deactivate logs one).
service_args=(--config "$scenario" --log-level debug --summary-period 0)
start shard-a "$ns_svc" env SKYLINK_NETSVC_BIN="$netsvc" bash "$launcher" shard \
  --shard 1-20 "${connect[@]}" --udp-only -- "${service_args[@]}"
shard_a=$last
start shard-b "$ns_svc" env SKYLINK_NETSVC_BIN="$netsvc" bash "$launcher" shard \
  --shard 21-40 "${connect[@]}" --udp-only -- "${service_args[@]}"
shard_b=$last
wait_log shard-a 'ready: domain=0 ' 30 "$shard_a"
wait_log shard-b 'ready: domain=0 ' 30 "$shard_b"
in_namespace "$shard_a" "$ns_svc" "shard A"
in_namespace "$shard_b" "$ns_svc" "shard B"
watched+=("$shard_a" "shard A" "$shard_b" "shard B")

start agent "$ns_agents" env SKYLINK_AGENT_BIN="$agent" bash "$launcher" agents \
  --uavs 1-40 "${connect[@]}" --udp-only -- \
  --config "$scenario" --seed-base 1 --policy ucb --timeout-s 30 --out "$tmp/agent"
agent_pid=$last
# The launcher's line: `ip netns exec` has entered the namespace (before, the pid is still
# `ip` in the host's).
wait_log agent 'skylink-launch: role=agents' 10 "$agent_pid"
in_namespace "$agent_pid" "$ns_agents" "the agent"
expect_exit "$agent_pid" 45 0 "the agent" "${watched[@]}"
flown=$SECONDS

# --- checks --------------------------------------------------------------------------------
if [[ $mode == secured ]]; then
  grep -qE 'skylink-launch: role=agents: exec .*--udp-only --security-dir ' "$tmp/agent.log" ||
    fail "the launcher did not report --udp-only and --security-dir (and no" \
      "ROS_DISCOVERY_SERVER) for the agent"
  # expect_security <log name> <identity>: its first "security: on|off" line is on, as it.
  expect_security() {
    local line
    line=$(grep -E '\] security: (on|off)' "$tmp/$1.log" | head -n 1)
    [[ $line == *"security: on, identity CN=$2,O=Skylink"[\ ,]* ]] ||
      fail "$1.log: expected 'security: on, identity CN=$2,O=Skylink', got: '$line'"
  }
  expect_security shard-a netsvc
  expect_security shard-b netsvc
  expect_security agent agents-fleet
else
  grep -qE 'ROS_DISCOVERY_SERVER=[0-9.]+:[0-9]+ exec .*--udp-only' "$tmp/agent.log" ||
    fail "the launcher did not report ROS_DISCOVERY_SERVER and --udp-only for the agent"
fi
summaries=$(find "$tmp/agent" -mindepth 2 -maxdepth 2 -name summary.json -path '*/uav-*/*' | wc -l)
((summaries == 40)) || fail "the agent wrote $summaries UAV summaries, expected 40"
for ((uav = 1; uav <= 40; ++uav)); do
  grep -qE "^  \"segments\": $segments,?\$" "$tmp/agent/uav-$uav/summary.json" 2>/dev/null ||
    fail "uav-$uav/summary.json missing or not of $segments segments"
done
grep -qE '^  "done": 40,$' "$tmp/agent/fleet.json" || fail "fleet.json: done is not 40"
grep -qE 'uavs=1-40 policy=ucb: done=40 failed=0;' "$tmp/agent.log" ||
  fail "the agent's log does not report done=40 failed=0"

# shard_registered <log name>: the uav_ids of its "uav=N: registered" lines, sorted, one a
# line, repeats kept (a UAV registered twice shows twice).
shard_registered() {
  sed -nE 's/.*\] uav=([0-9]+): registered .*/\1/p' "$tmp/$1.log" | sort -n
}
[[ $(shard_registered shard-a) == "$(seq 1 20)" ]] ||
  fail "shard A did not register exactly uavs 1-20 once each: $(shard_registered shard-a | xargs)"
[[ $(shard_registered shard-b) == "$(seq 21 40)" ]] ||
  fail "shard B did not register exactly uavs 21-40 once each: $(shard_registered shard-b | xargs)"

for shard in a b; do
  pid_var=shard_$shard
  pid=${!pid_var}
  alive "$pid" || fail "shard ${shard^^} died while the agent flew"
  kill -TERM "$pid"
  expect_exit "$pid" 30 0 "shard ${shard^^} after SIGTERM"
  grep -qE 'finalized: DDS entities deleted' "$tmp/shard-$shard.log" ||
    fail "shard ${shard^^} did not log its clean shutdown"
  last_summary=$(grep -E '\] summary: uavs ' "$tmp/shard-$shard.log" | tail -n 1)
  [[ $last_summary == *"(since start: done=20 expired=0 failed=0)"* ]] ||
    fail "shard ${shard^^}: expected since start done=20 expired=0 failed=0, got: $last_summary"
done
if grep -E '\] \[(error|critical)\]' "$tmp/shard-a.log" "$tmp/shard-b.log"; then
  fail "a shard logged errors"
fi
how="" # the default mode's line is today's
if [[ $mode == secured ]]; then
  how=", secured, by simple discovery"
else
  alive "$ds" || fail "the discovery server died"
  kill -INT "$ds" # fast-discovery-server stops cleanly on SIGINT (SIGTERM just kills it)
  expect_exit "$ds" 10 0 "the discovery server after SIGINT"
fi
echo "$name: 40 UAVs over 3 hosts in $((flown - started)) s, every UAV by its own shard$how"
