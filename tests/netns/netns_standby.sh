#!/usr/bin/env bash
# netns_standby: a primary and a hot standby on two "hosts", the primary's host cut off the
# network mid-flight. Network namespaces of this test's own:
#
#   sk-primary-<pid>  10.<a>.<b>.1  skylink-netsvc --shard 1-80 (the primary)
#   sk-standby-<pid>  10.<a>.<b>.2  skylink-netsvc --shard 1-80 --standby
#   sk-agents-<pid>   10.<a>.<b>.3  skylink-agent --uavs 1-40, later the reference 41-80
#   sk-ds-<pid>       10.<a>.<b>.4  fast-discovery-server (id 0), discovery-server mode only
#   sk-sw-<pid>       the "switch": a bridge holding the other end of each host's veth
#
# Every program is started through deploy/launch/skylink-launch.sh with --udp-only, as in
# netns_fleet, so the only way between them is UDP through the bridge. Two modes:
#
#   simple (default, netns_standby)  they find each other by simple discovery (multicast over
#       the bridge, as netns_fleet_secured).
#   discovery-server (netns_standby_ds)  a Discovery Server runs on a host of its own (so the
#       cut takes the primary off it too), started by the launcher as in netns_fleet, and
#       every service and agent gets --discovery 10.<a>.<b>.4:<port>. A Fast DDS 2.9 Discovery
#       Server tells a client only of the endpoints on topics it has an endpoint of itself:
#       the standby sees the primary's registration_status writer only through its own
#       registration_status reader, which takes no sample (docs/dds.md, "Hot standby").
#       Without it the standby takes over 2 s after it became active, while the primary
#       speaks, and the test fails before the cut.
#
# Both services run with the realtime clock (a mission lasts about 5 wall seconds, so the cut
# lands mid-flight) and --resume; the agent keeps its commands.
#
# Once every UAV flew segment k (a random one of 1-4) on both services, the primary's port on
# the bridge is taken down: its host is cut off, its process keeps running. A host cut off
# the network is handled like a killed primary, after the participant lease (5 s; docs/dds.md,
# "Hot standby"): the standby logs `takeover:`; the agent exits 0 with all 40 UAVs done, each
# resumed once (fleet.json resumes 40) and none flown again from segment 0; each segments.csv
# equals, byte for byte, an undisturbed flight of the same rd_seed (UAVs 41-80, flown
# afterwards by a reference agent against the standby). At the end the primary, still
# running on its cut-off host, stops cleanly on SIGTERM and has finished no flight (since
# start done=0, no `uav=N: done`); the standby finished all 80, logs no error and stops
# cleanly. Discovery-server mode also: the launcher reports ROS_DISCOVERY_SERVER for every
# service and agent, the Discovery Server outlives the agents and exits 0 on SIGINT. Skips
# (exit 77) when not root or when the namespaces or links cannot be made. Every wait is
# bounded; the trap stops every process and deletes every namespace and link; logs are
# printed on failure (NETNS_KEEP=1 keeps the temp dir of a passing run too).
#   bash netns_standby.sh <skylink-netsvc> <skylink-agent> [simple|discovery-server]
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
launcher="$here/../../deploy/launch/skylink-launch.sh"
# shellcheck source-path=SCRIPTDIR source=netns_hosts.sh
source "$here/netns_hosts.sh"
# shellcheck source-path=SCRIPTDIR source=../lib/stop_processes.sh
source "$here/../lib/stop_processes.sh"
# shellcheck source-path=SCRIPTDIR source=netns_lib.sh
source "$here/netns_lib.sh"
scenario="$here/../e2e/config/e2e.yaml"
usage="usage: bash netns_standby.sh <skylink-netsvc> <skylink-agent> [simple|discovery-server]"
(($# == 2 || $# == 3)) || { echo "$usage" >&2; exit 2; }
mode=${3:-simple}
case "$mode" in
simple) name=netns_standby ;;
discovery-server) name=netns_standby_ds ;;
*) echo "netns_standby: unknown mode '$mode'; $usage" >&2; exit 2 ;;
esac
readonly name mode poll_s=0.1 port=11811 segments=40

netsvc=$1
agent=$2
[[ -x $netsvc ]] || fail "skylink-netsvc not executable: $netsvc"
[[ -x $agent ]] || fail "skylink-agent not executable: $agent"
[[ -r $launcher && -r $scenario ]] || fail "launcher or scenario missing: $launcher $scenario"
(($(id -u) == 0)) || skip "not root (uid $(id -u))"
command -v ip >/dev/null || skip "no ip command (Debian package iproute2)"
if [[ $mode == discovery-server ]]; then
  command -v fast-discovery-server >/dev/null ||
    fail "no fast-discovery-server (Debian package fastdds-tools)"
fi
# The test gives every connection option itself: none may come from the environment.
unset ROS_DISCOVERY_SERVER SKYLINK_DISCOVERY SKYLINK_SECURITY_DIR SKYLINK_SECURITY_IDENTITY

id=$$
ns_primary=sk-primary-$id
ns_standby=sk-standby-$id
ns_agents=sk-agents-$id
ns_ds=sk-ds-$id
ns_sw=sk-sw-$id
# 10.a.b.0/24 from the pid, as netns_fleet: isolated namespaces, no clash with a real network.
net="10.$((64 + (id >> 8) % 128)).$((id % 256))"
# The hosts in the order of their addresses: the Discovery Server's, when there is one, last.
hosts=("$ns_primary" "$ns_standby" "$ns_agents")
if [[ $mode == discovery-server ]]; then
  hosts+=("$ns_ds")
  ds_ip=$net.4
fi
# The primary is the first host: its veth's peer on the bridge is h1.
primary_port=h1
namespaces=()
pids=()
tmp=""

netns_prefix="sk-(primary|standby|agents|ds|sw)"
netns_made=("$ns_sw" "${hosts[@]}")
trap netns_cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# --- the network ---------------------------------------------------------------------------
netns_hosts_make skip "$ns_sw" "$net" "${hosts[@]}"
tmp=$(mktemp -d -t "skylink-$name.XXXXXX")
echo "$name: namespaces ${namespaces[*]} net=$net.0/24 dir=$tmp"

# missing_uavs <log name> <first> <last> <format with %d>: the ids among first..last that
# have no line matching the regex printf(format, id).
missing_uavs() {
  local file="$tmp/$1.log" uav missing=()
  for ((uav = $2; uav <= $3; ++uav)); do
    # shellcheck disable=SC2059
    grep -qE -- "$(printf "$4" "$uav")" "$file" || missing+=("$uav")
  done
  echo "${missing[*]}"
}

# wait_uavs <log name> <first> <last> <format> <seconds> <pid>: until every UAV has its line;
# fails at the deadline or when the process ends first.
wait_uavs() {
  local deadline=$((SECONDS + $5)) missing
  while :; do
    missing=$(missing_uavs "$1" "$2" "$3" "$4")
    [[ -z $missing ]] && return 0
    alive "$6" || fail "pid $6 ended; $1.log has no /$4/ for uavs $missing"
    ((SECONDS < deadline)) || fail "$1.log: no /$4/ within $5 s for uavs $missing"
    sleep "$poll_s"
  done
}

# check_flights <out dir> <first> <last>: a summary.json of every segment and a segments.csv
# of one row per segment (0, 1, ... in order) for each UAV, and fleet.json counts them done.
check_flights() {
  local dir=$1 uav n=$(($3 - $2 + 1)) rows
  rows=$(seq 0 $((segments - 1)))
  for ((uav = $2; uav <= $3; ++uav)); do
    grep -qE "^  \"segments\": $segments,?\$" "$dir/uav-$uav/summary.json" 2>/dev/null ||
      fail "$dir/uav-$uav/summary.json missing or not of $segments segments"
    [[ $(tail -n +2 "$dir/uav-$uav/segments.csv" | cut -d, -f1) == "$rows" ]] ||
      fail "$dir/uav-$uav/segments.csv: segment column is not 0..$((segments - 1))"
  done
  grep -qE "^  \"done\": $n,\$" "$dir/fleet.json" || fail "$dir/fleet.json: done is not $n"
  grep -qE '^  "failed": 0,$' "$dir/fleet.json" || fail "$dir/fleet.json: failed is not 0"
}

# last_summary <log name>: the service's last summary line (deactivate logs one last).
last_summary() {
  grep -E '\] summary: uavs ' "$tmp/$1.log" | tail -n 1
}

# stop_service <pid> <log name> <what>: SIGTERM; exit 0 within 30 s and a clean shutdown.
stop_service() {
  alive "$1" || fail "$3 (pid $1) is not running before SIGTERM"
  kill -TERM "$1"
  expect_exit "$1" 30 0 "$3 after SIGTERM"
  grep -qE 'finalized: DDS entities deleted' "$tmp/$2.log" || fail "$3 did not log its clean shutdown"
}

# connect: how the services and the agents find each other (nothing: simple discovery);
# watched: the processes that must outlive an agent besides the standby.
connect=()
watched=()
if [[ $mode == discovery-server ]]; then
  start discovery "$ns_ds" bash "$launcher" discovery --ip "$ds_ip" --port "$port"
  ds=$last
  wait_log discovery '### Server is running ###' 10 "$ds"
  in_namespace "$ds" "$ns_ds" "the discovery server"
  watched+=("$ds" "the discovery server")
  connect=(--discovery "$ds_ip:$port")
fi

# trace: every flown segment is logged; a summary a second.
service_args=(--config "$scenario" --log-level trace --summary-period 1 --clock realtime
  --time-scale 0.02 --resume)
start primary "$ns_primary" env SKYLINK_NETSVC_BIN="$netsvc" bash "$launcher" shard \
  --shard 1-80 "${connect[@]}" --udp-only -- "${service_args[@]}"
primary=$last
wait_log primary 'ready: domain=0 ' 30 "$primary"
start standby "$ns_standby" env SKYLINK_NETSVC_BIN="$netsvc" bash "$launcher" shard \
  --shard 1-80 "${connect[@]}" --udp-only -- "${service_args[@]}" --standby
standby=$last
wait_log standby 'ready: domain=0 ' 30 "$standby"
in_namespace "$primary" "$ns_primary" "the primary"
in_namespace "$standby" "$ns_standby" "the standby"
grep -q "standby: following shard '1-80'" "$tmp/standby.log" || fail "the standby did not say so"

# --timeout-s: the UAVs hear nothing between the cut and the standby's takeover.
agent_args=(--config "$scenario" --seed-base 1 --timeout-s 60 --keep-commands)
start agent "$ns_agents" env SKYLINK_AGENT_BIN="$agent" bash "$launcher" agents \
  --uavs 1-40 "${connect[@]}" --udp-only -- "${agent_args[@]}" --out "$tmp/agent"
agent_pid=$last
wait_log agent 'skylink-launch: role=agents' 10 "$agent_pid"
in_namespace "$agent_pid" "$ns_agents" "the agent"
started=$SECONDS

# The cut: once every UAV flew segment k, a random one of 1-4, on both services.
k=$((1 + RANDOM % 4))
wait_uavs primary 1 40 "\\] uav=%d seg=$k: flown " 60 "$agent_pid"
wait_uavs standby 1 40 "\\] uav=%d seg=$k: flown " 10 "$agent_pid"
if grep -q 'takeover:' "$tmp/standby.log"; then
  fail "the standby took over while the primary was on the network"
fi
ip -n "$ns_sw" link set "$primary_port" down || fail "cannot take the primary's bridge port down"
cut=$SECONDS
if grep -qE '\] uav=([1-9]|[1-3][0-9]|40): done$' "$tmp/primary.log"; then
  fail "a UAV finished before the cut; the test proves nothing"
fi
alive "$primary" || fail "the primary ended at the cut"

wait_log standby 'takeover: no other service speaks for shard' 30 "$standby"
took_over=$SECONDS
expect_exit "$agent_pid" 90 0 "the agent" "$standby" "the standby" "${watched[@]}"
flown=$SECONDS

# --- checks --------------------------------------------------------------------------------
check_flights "$tmp/agent" 1 40
missing=$(missing_uavs agent 1 40 \
  'uav=%d seg=[0-9]+: a new service accepted the registration; the flight goes on where it is')
[[ -z $missing ]] || fail "the agent did not resume uavs $missing"
if grep -q 'flying the mission again from segment 0' "$tmp/agent.log"; then
  fail "the agent restarted a flight from segment 0"
fi
resumes=$(sed -nE 's/^  "resumes": ([0-9]+),?$/\1/p' "$tmp/agent/fleet.json")
[[ $resumes == 40 ]] || fail "fleet.json: resumes=$resumes, not 40 (one takeover per UAV)"
gap_s=$(grep -A 3 '"longest_kpi_gap"' "$tmp/agent/fleet.json" |
  sed -nE 's/^ *"s": ([0-9.e+-]+),?$/\1/p')

# The reference: the same 40 rd_seeds, undisturbed (the standby speaks now).
start reference "$ns_agents" env SKYLINK_AGENT_BIN="$agent" bash "$launcher" agents \
  --uavs 41-80 "${connect[@]}" --udp-only -- "${agent_args[@]}" --out "$tmp/reference"
reference=$last
expect_exit "$reference" 90 0 "the reference agent" "$standby" "the standby" \
  "${watched[@]}"
check_flights "$tmp/reference" 41 80
for ((uav = 1; uav <= 40; ++uav)); do
  cmp -s "$tmp/agent/uav-$uav/segments.csv" "$tmp/reference/uav-$((uav + 40))/segments.csv" ||
    fail "uav=$uav: segments.csv differs from the undisturbed flight (uav=$((uav + 40)))"
done

# The primary ran on, unheard, on its cut-off host: it finished no flight.
alive "$primary" || fail "the primary ended on its cut-off host"
stop_service "$primary" primary "the cut-off primary"
if grep -qE '\] uav=[0-9]+: done$' "$tmp/primary.log"; then
  fail "the cut-off primary finished a flight"
fi
[[ $(last_summary primary) == *"(since start: done=0 "* ]] ||
  fail "the cut-off primary counts missions done: $(last_summary primary)"
missing=$(missing_uavs standby 1 80 '\] uav=%d: done$')
[[ -z $missing ]] || fail "the standby did not finish uavs $missing"
stop_service "$standby" standby "the standby"
[[ $(last_summary standby) == *"(since start: done=80 expired=0 failed=0)"* ]] ||
  fail "the standby: expected since start done=80 expired=0 failed=0, got: $(last_summary standby)"
if grep -E '\] \[(error|critical)\]' "$tmp/standby.log"; then
  fail "the standby logged errors (above)"
fi
how="" # simple mode's line is today's
if [[ $mode == discovery-server ]]; then
  for log in primary standby agent reference; do
    grep -qE "skylink-launch: role=[a-z]+: ROS_DISCOVERY_SERVER=$ds_ip:$port exec .*--udp-only" \
      "$tmp/$log.log" ||
      fail "$log.log: the launcher did not report ROS_DISCOVERY_SERVER=$ds_ip:$port and --udp-only"
  done
  alive "$ds" || fail "the discovery server died"
  kill -INT "$ds" # fast-discovery-server stops cleanly on SIGINT (SIGTERM just kills it)
  expect_exit "$ds" 10 0 "the discovery server after SIGINT"
  how=", through a Discovery Server"
fi
echo "$name: cut the primary's host off after segment $k; the standby took over" \
  "$((took_over - cut)) s later; 40 UAVs done in $((flown - started)) s, longest wait for a" \
  "KPI ${gap_s} s$how"
