#!/usr/bin/env bash
# Two service shards on two hosts against the sum of two single shards measured the same way:
# skylink-stress over network-namespace hosts, UDP only, every program found through a Fast
# DDS Discovery Server (ROS_DISCOVERY_SERVER). Five namespaces of this run's own:
#
#   sks-ds-<pid>      10.<a>.<b>.1  fast-discovery-server (deploy/launch/skylink-launch.sh)
#   sks-a-<pid>       10.<a>.<b>.2  shard host A: a skylink-netsvc
#   sks-b-<pid>       10.<a>.<b>.3  shard host B: a skylink-netsvc
#   sks-agents-<pid>  10.<a>.<b>.4  skylink-stress and its agent processes
#   sks-sw-<pid>      the "switch": a bridge holding the other end of each host's veth
#
# skylink-stress's --service is a wrapper (written to the temp dir) that puts shard
# $SKYLINK_STRESS_SHARD on its host with `exec ip netns exec`, so the pid skylink-stress reads
# /proc of is the service's own. For N UAVs (UAVS) over P agent processes (PROCS), REPS times,
# interleaved:
#   a     one shard alone on host A, uav_ids 1..N/2        (--uavs N/2 --shards 1)
#   b     one shard alone on host B, the other N/2          (--first-uav-id N/2+1 --shards 1)
#   both  two shards, A and B, all N UAVs                   (--uavs N --shards 2)
# and prints every run, the medians, and both / (a + b) of the median throughputs.
#   sudo bash scripts/stress-shards.sh
#   UAVS=400 PROCS=2 SEGMENTS=10 REPS=1 sudo -E bash scripts/stress-shards.sh
# Options (environment): UAVS (2000), PROCS (4), SEGMENTS (20, per mission), REPS (3), RAMP_S
# (2), DURATION_S (300, per run), BUILD (build, the build tree), OUT (out/stress-shards),
# STRESS_ARGS (more skylink-stress options for every run, e.g. "--qos-file my_qos.xml").
# Outputs in $OUT/<run>-<rep>/ (skylink-stress's stress.json, netsvc*.log, ...), its stdout and
# stderr in $OUT/<run>-<rep>.txt and .err, the table in $OUT/table.md. Must be run as root
# (exit 2 otherwise). Exit 0 when every run passed, 1 otherwise.
set -euo pipefail
cd "$(dirname "$0")/.."
readonly me=stress-shards port=11811 poll_s=0.2
uavs=${UAVS:-2000}
procs=${PROCS:-4}
segments=${SEGMENTS:-20}
reps=${REPS:-3}
ramp_s=${RAMP_S:-2}
duration_s=${DURATION_S:-300}
build=${BUILD:-build}
out=${OUT:-out/stress-shards}
read -r -a extra_args <<<"${STRESS_ARGS:-}"
launcher=deploy/launch/skylink-launch.sh
# shellcheck source-path=SCRIPTDIR source=../tests/netns/netns_hosts.sh
source tests/netns/netns_hosts.sh
# shellcheck source-path=SCRIPTDIR source=../tests/lib/stop_processes.sh
source tests/lib/stop_processes.sh

die() {
  echo "$me: $*" >&2
  exit 2
}
(($(id -u) == 0)) || die "must be run as root (network namespaces): sudo bash $0"
for v in uavs procs segments reps; do
  [[ ${!v} =~ ^[1-9][0-9]*$ ]] || die "${v^^}: got '${!v}', allowed a whole number >= 1"
done
((uavs >= 2)) || die "UAVS: got '$uavs', allowed 2 or more (one shard each)"
[[ $duration_s =~ ^[1-9][0-9]*$ ]] || die "DURATION_S: got '$duration_s', allowed whole seconds"
stress=$(realpath -e "$build/clients/stress/skylink-stress" 2>/dev/null) ||
  die "no $build/clients/stress/skylink-stress (BUILD=$build; scripts/build.sh skylink-stress)"
netsvc=$(realpath -e "$build/services/netsvc/skylink-netsvc" 2>/dev/null) ||
  die "no $build/services/netsvc/skylink-netsvc (BUILD=$build)"
command -v ip >/dev/null || die "no ip command (Debian package iproute2)"
command -v fast-discovery-server >/dev/null ||
  die "no fast-discovery-server (Debian package fastdds-tools)"
command -v python3 >/dev/null || die "no python3 (for the table)"
mkdir -p "$out"
out=$(realpath "$out")

id=$$
ns_ds=sks-ds-$id
ns_a=sks-a-$id
ns_b=sks-b-$id
ns_agents=sks-agents-$id
ns_sw=sks-sw-$id
hosts=("$ns_ds" "$ns_a" "$ns_b" "$ns_agents")
# 10.a.b.0/24 from the pid (a in 64-191): the namespaces are isolated, it cannot clash.
net="10.$((64 + (id >> 8) % 128)).$((id % 256))"
ds_ip=$net.1
# shellcheck disable=SC2034 # filled and read by netns_hosts.sh
namespaces=()
pids=()
tmp=""

alive() { kill -0 "$1" 2>/dev/null; }

# On exit, whatever the reason: TERM every child (the discovery server: INT, on which it
# stops cleanly), KILL what is left after 10 s and anything else still in our namespaces,
# delete the links and the namespaces.
# shellcheck disable=SC2317 # run by the EXIT trap
cleanup() {
  local rc=$?
  set +e
  trap - EXIT INT TERM
  [[ -n ${ds:-} ]] && alive "$ds" && kill -INT "$ds" 2>/dev/null # it stops cleanly on INT
  stop_processes "$me" "$poll_s" "${pids[@]}"
  [[ -n ${ds:-} ]] && stop_processes "$me" "$poll_s" --signal INT "$ds"
  netns_hosts_remove "sks-(ds|a|b|agents|sw)" "$id" "$ns_sw" "${hosts[@]}" || rc=1
  [[ -n $tmp ]] && rm -rf "$tmp"
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# --- the network ---------------------------------------------------------------------------
# shellcheck disable=SC2317 # called by netns_hosts_make
network_error() {
  echo "$me: $*" >&2
  exit 3
}
netns_hosts_make network_error "$ns_sw" "$net" "${hosts[@]}" # the i-th host at $net.<i>
tmp=$(mktemp -d -t "skylink-$me.XXXXXX")
echo "$me: hosts ${hosts[*]} on $net.0/24; $uavs UAVs, $procs agent processes, $segments" \
  "segments, $reps reps; outputs in $out"

# --- the Discovery Server ------------------------------------------------------------------
ip netns exec "$ns_ds" bash "$launcher" discovery --ip "$ds_ip" --port "$port" \
  >"$out/discovery.log" 2>&1 &
ds=$!
deadline=$((SECONDS + 10))
until grep -q '### Server is running ###' "$out/discovery.log" 2>/dev/null; do
  alive "$ds" || { cat "$out/discovery.log" >&2; echo "$me: the discovery server ended" >&2; exit 3; }
  ((SECONDS < deadline)) || { echo "$me: the discovery server is not running after 10 s" >&2; exit 3; }
  sleep "$poll_s"
done

# --- the service wrapper: shard i on the i-th of $STRESS_SHARD_HOSTS -------------------------
wrapper=$tmp/netsvc-on-host.sh
cat >"$wrapper" <<EOF
#!/usr/bin/env bash
# skylink-stress --service: skylink-netsvc shard \$SKYLINK_STRESS_SHARD in the namespace named
# by the shard's word of \$STRESS_SHARD_HOSTS; exec all the way, so the pid stays the same.
set -euo pipefail
read -r -a hosts <<<"\${STRESS_SHARD_HOSTS:?}"
shard=\${SKYLINK_STRESS_SHARD:?}
ns=\${hosts[shard]:?no host for shard \$shard in STRESS_SHARD_HOSTS=\$STRESS_SHARD_HOSTS}
echo "$me: shard \$shard (pid \$\$) on host \$ns"
exec ip netns exec "\$ns" $(printf '%q' "$netsvc") "\$@"
EOF
chmod +x "$wrapper"

# --- the runs ------------------------------------------------------------------------------
half=$((uavs / 2))
failed=0
# run <name> <shard hosts> <skylink-stress options...>: in the agents host, bounded by
# DURATION_S + 60 s (then SIGTERM: skylink-stress stops the agents and reports; 30 s later KILL).
run() {
  local name=$1 shard_hosts=$2 dir="$out/$1" pid code=0 deadline termed=0 expected i log
  shift 2
  rm -rf "$dir"
  ip netns exec "$ns_agents" env ROS_DISCOVERY_SERVER="$ds_ip:$port" \
    STRESS_SHARD_HOSTS="$shard_hosts" "$stress" "$@" --procs "$procs" \
    --max-segments "$segments" --ramp-s "$ramp_s" --duration-s "$duration_s" --udp-only \
    --service "$wrapper" --out "$dir" "${extra_args[@]}" >"$dir.txt" 2>"$dir.err" &
  pid=$!
  pids+=("$pid")
  deadline=$((SECONDS + duration_s + 60))
  while alive "$pid"; do
    if ((!termed && SECONDS >= deadline)); then
      echo "$me: $name still running after $((duration_s + 60)) s: SIGTERM" >&2
      kill -TERM "$pid" 2>/dev/null
      termed=1
    elif ((SECONDS >= deadline + 30)); then
      kill -KILL "$pid" 2>/dev/null
    fi
    sleep "$poll_s"
  done
  wait "$pid" || code=$?
  alive "$ds" || { echo "$me: the discovery server died during $name" >&2; exit 3; }
  if ((code != 0)); then
    echo "$me: $name: skylink-stress exited with $code (see $dir.txt, $dir.err)" >&2
    failed=1
  fi
  # Each shard's log starts with the wrapper's line: the shard ran on the host meant for it.
  read -r -a expected <<<"$shard_hosts"
  for i in "${!expected[@]}"; do
    log=$dir/netsvc-$i.log
    ((${#expected[@]} == 1)) && log=$dir/netsvc.log
    grep -qE "^$me: shard $i \(pid [0-9]+\) on host ${expected[i]}\$" "$log" 2>/dev/null || {
      echo "$me: $name: $log does not show shard $i on host ${expected[i]}" >&2
      failed=1
    }
  done
  echo "$me: $name done (exit $code)"
}

for r in $(seq 1 "$reps"); do
  run "a-$r" "$ns_a" --uavs "$half" --first-uav-id 1 --shards 1
  run "b-$r" "$ns_b" --uavs "$((uavs - half))" --first-uav-id "$((half + 1))" --shards 1
  run "both-$r" "$ns_a $ns_b" --uavs "$uavs" --first-uav-id 1 --shards 2
done

python3 - "$out" "$reps" <<'PY' | tee "$out/table.md"
import json, statistics, sys
out, reps = sys.argv[1], int(sys.argv[2])
cols = [("uavs", lambda j: j["options"]["uavs"], "{:.0f}"),
        ("segments", lambda j: j["kpis"]["segments"], "{:.0f}"),
        ("seg/s", lambda j: j["throughput"]["segments_per_s"], "{:.0f}"),
        ("sustained/s", lambda j: j["throughput"]["sustained_segments_per_s"], "{:.0f}"),
        ("loop p99 ms", lambda j: j["loop_ms"]["p99"], "{:.2f}"),
        ("svc us/seg", lambda j: j["service"]["cpu_us_per_segment"], "{:.0f}"),
        ("svc CPU s", lambda j: j["service"]["cpu_s"], "{:.2f}")]
medians = {}
print("| run | " + " | ".join(c for c, _, _ in cols) + " | verdict |")
print("|---" * (len(cols) + 2) + "|")
for name in ("a", "b", "both"):
    rows = []
    for r in range(1, reps + 1):
        try:
            j = json.load(open(f"{out}/{name}-{r}/stress.json"))
        except (OSError, ValueError):
            print(f"| {name}-{r} | " + " | ".join("-" for _ in cols) + " | NO REPORT |")
            continue
        rows.append(j)
        print(f"| {name}-{r} | " + " | ".join(fmt.format(f(j)) for _, f, fmt in cols) +
              f" | {'PASS' if not j['problems'] else 'FAIL'} |")
    if rows:
        medians[name] = [statistics.median(f(j) for j in rows) for _, f, _ in cols]
        print(f"| **{name} median** | " +
              " | ".join(fmt.format(m) for m, (_, _, fmt) in zip(medians[name], cols)) + " | |")
if all(n in medians for n in ("a", "b", "both")):
    for label, k in (("seg/s", 2), ("sustained/s", 3)):
        a, b, both = medians["a"][k], medians["b"][k], medians["both"][k]
        ratio = f"{both / (a + b):.3f}" if a > 0 and b > 0 else "n/a (a run too short)"
        print(f"\n{label}: both {both:.0f} / (a {a:.0f} + b {b:.0f}) = {ratio}", end="")
    print()
else:
    print("\nratio: not every configuration has a report")
PY
grep -q '| NO REPORT |\|| FAIL |' "$out/table.md" && failed=1
exit "$failed"
