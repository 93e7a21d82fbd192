# shellcheck shell=bash
# netns_hosts.sh: "hosts" in network namespaces on one bridge, for tests/netns/netns_fleet.sh
# and scripts/stress-shards.sh (sourced; bash). The host's own network is never touched:
# every link is created inside the namespaces.
#
#   netns_hosts_make <on_error> <switch ns> <net> <host ns>...
#       creates the switch namespace with bridge br0 and each host namespace with eth0 on
#       the bridge, the i-th host at <net>.<i>/24 (i from 1). Every namespace made is added
#       to the caller's array `namespaces` as soon as it exists, so a cleanup trap can remove
#       it. A step that fails calls `<on_error> "<what>: ip <args>: <message>"` (a skip in a
#       test, a hard error in a script), which must not return.
#   netns_hosts_remove <prefix regex> <id> <switch ns> <host ns>...
#       kills what still runs in the caller's `namespaces`, deletes the links and the
#       namespaces, and fails (status 1, a line on stderr) if one of
#       ^<prefix regex>-<id> is left. Safe under `set -e`: it always runs to the end.

netns_hosts_step() { # <on_error> <what> <ip args...>
  local on_error=$1 what=$2 out
  shift 2
  out=$(ip "$@" 2>&1) || "$on_error" "$what: ip $*: $out"
}

netns_hosts_make() {
  local on_error=$1 sw=$2 net=$3 ns number=1
  shift 3
  for ns in "$sw" "$@"; do
    netns_hosts_step "$on_error" "namespace $ns" netns add "$ns"
    namespaces+=("$ns")
  done
  netns_hosts_step "$on_error" "bridge" -n "$sw" link add br0 type bridge
  netns_hosts_step "$on_error" "bridge up" -n "$sw" link set br0 up
  netns_hosts_step "$on_error" "switch loopback" -n "$sw" link set lo up
  for ns in "$@"; do # eth0 in the host, its peer h<i> on the bridge
    netns_hosts_step "$on_error" "veth h$number" \
      -n "$ns" link add eth0 type veth peer name "h$number" netns "$sw"
    netns_hosts_step "$on_error" "bridge port h$number" -n "$sw" link set "h$number" master br0
    netns_hosts_step "$on_error" "bridge port h$number up" -n "$sw" link set "h$number" up
    netns_hosts_step "$on_error" "address $net.$number" -n "$ns" addr add "$net.$number/24" dev eth0
    netns_hosts_step "$on_error" "eth0 up in $ns" -n "$ns" link set eth0 up
    netns_hosts_step "$on_error" "loopback in $ns" -n "$ns" link set lo up
    number=$((number + 1))
  done
}

netns_hosts_remove() {
  local prefix=$1 id=$2 sw=$3 ns pid rc=0
  shift 3
  for ns in "${namespaces[@]}"; do
    for pid in $(ip netns pids "$ns" 2>/dev/null); do kill -KILL "$pid" 2>/dev/null || true; done
  done
  for ns in "$@"; do ip -n "$ns" link del eth0 2>/dev/null || true; done # and its bridge peer
  ip -n "$sw" link del br0 2>/dev/null || true
  for ns in "${namespaces[@]}"; do
    ip netns del "$ns" 2>/dev/null || { echo "cannot delete namespace $ns" >&2; rc=1; }
  done
  if ip netns list 2>/dev/null | grep -qE -- "^$prefix-$id( |$)"; then
    echo "namespaces left behind: $(ip netns list | grep -E -- "-$id( |$)")" >&2
    rc=1
  fi
  return "$rc"
}
