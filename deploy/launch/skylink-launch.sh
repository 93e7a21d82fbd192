#!/usr/bin/env bash
# skylink-launch: starts one Skylink role in the foreground (docs/deploy.md, "Launcher").
#
#   skylink-launch.sh [--dry-run] discovery [--ip IP] [--port P]
#   skylink-launch.sh [--dry-run] shard     --shard 1-5000 | --service-config FILE
#                                           [--discovery IP:PORT] [--udp-only] [-- netsvc args]
#   skylink-launch.sh [--dry-run] agents    --uavs 1-500 [--discovery IP:PORT] [--udp-only]
#                                           -- --out DIR [agent args]
#   skylink-launch.sh health [--metrics HOST:PORT]
#   shard also takes [--metrics HOST:PORT] (its Prometheus endpoint, service.metrics_listen)
#   shard and agents also take [--security-dir DIR [--security-identity NAME]]
#
# The launcher execs the program (same pid), so SIGTERM and SIGINT from systemd, a container
# runtime or a shell reach it directly. --discovery sets ROS_DISCOVERY_SERVER, which makes
# Fast DDS 2.9 join that Discovery Server as a client instead of discovering by multicast.
# Every option has an environment variable, used when the option is not given (the role
# files of deploy/config/roles and the systemd units set them):
#
#   --ip SKYLINK_DISCOVERY_IP (0.0.0.0)      --port SKYLINK_DISCOVERY_PORT (11811)
#   --shard SKYLINK_SHARD                    --service-config SKYLINK_SERVICE_CONFIG
#   --uavs SKYLINK_UAVS                      --discovery SKYLINK_DISCOVERY
#   --udp-only SKYLINK_UDP_ONLY (true/1)     extra args SKYLINK_NETSVC_ARGS, SKYLINK_AGENT_ARGS
#                                            (split at whitespace, before the ones after --)
#   --metrics SKYLINK_METRICS
#   --security-dir SKYLINK_SECURITY_DIR      --security-identity SKYLINK_SECURITY_IDENTITY
#                                            (default netsvc for a shard, agents-fleet for agents)
#
# Programs: $SKYLINK_NETSVC_BIN / $SKYLINK_AGENT_BIN / $SKYLINK_DISCOVERY_SERVER_BIN (a full
# path), else for Skylink's own $SKYLINK_BIN/<name>, else <name> on PATH, else (Skylink's
# own) the repository's build/ tree.
# Exit codes: 2 bad usage, 127 program not found; otherwise the program's own.
set -euo pipefail

readonly me=skylink-launch
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"

usage() {
  cat <<'EOF'
usage: skylink-launch.sh [--dry-run] <role> [options] [-- program args]

roles:
  discovery  [--ip IP] [--port P]
             the Fast DDS Discovery Server, server id 0 (fast-discovery-server, the program
             behind `fastdds discovery`); default 0.0.0.0:11811
  shard      --shard IDS | --service-config FILE  [--discovery IP:PORT] [--udp-only]
             one skylink-netsvc serving only the uav_ids IDS (e.g. 1-5000)
  agents     --uavs IDS [--discovery IP:PORT] [--udp-only] -- --out DIR [agent args]
             one skylink-agent process hosting the UAVs IDS (e.g. 1-500), writing their
             results to DIR (required: after --, or in SKYLINK_AGENT_ARGS)
  health     [--metrics HOST:PORT]
             a container's health check: exit 0 when the service's /metrics at HOST:PORT
             answers with its series; without a metrics address, when PID 1 runs

  --metrics HOST:PORT   shard: serve Prometheus metrics there (service.metrics_listen)

  --discovery IP:PORT   sets ROS_DISCOVERY_SERVER (several servers: "ip1:p1;ip2:p2")
  --udp-only            UDPv4 only, no shared memory (hosts that share no /dev/shm)
  --security-dir DIR    shard, agents: DDS Security with this scripts/make-pki.sh folder
  --security-identity NAME
                        the identity in DIR (default: netsvc for a shard, agents-fleet for
                        agents). A shard's service config may enable security itself instead.
                        Fast DDS 2.9 cannot authenticate through a Discovery Server: with
                        security, --discovery is refused (docs/deploy.md, "Security")
  --dry-run             print what would be started, start nothing
  -- ARGS               passed on to the program (skylink-netsvc --help, skylink-agent --help)
EOF
}

die_usage() {
  echo "$me: $*" >&2
  echo "$me: see '$0 --help'" >&2
  exit 2
}

# need_value <option> <remaining argument count>: the option must be followed by a value.
need_value() {
  (($2 >= 2)) || die_usage "$1 needs a value"
}

is_true() {
  case "${1,,}" in
  1 | true | yes | on) return 0 ;;
  "" | 0 | false | no | off) return 1 ;;
  *) die_usage "SKYLINK_UDP_ONLY: got '$1', allowed true, false, 1, 0, yes, no, on, off" ;;
  esac
}

check_port() {
  if [[ ! $2 =~ ^[0-9]{1,5}$ ]] || ((10#$2 < 1 || 10#$2 > 65535)); then
    die_usage "$1: got '$2', allowed a UDP port 1-65535"
  fi
}

# ROS_DISCOVERY_SERVER syntax of Fast DDS 2.9: host:port per server, servers separated by
# ';', an empty entry keeps a server id's place ("ip:port" is server 0, ";ip:port" server 1).
check_discovery() {
  local entry entries seen=0
  IFS=';' read -r -a entries <<<"$1"
  for entry in "${entries[@]}"; do
    [[ -z $entry ]] && continue
    [[ $entry =~ ^([^:]+|\[[0-9A-Fa-f:.]+\]):([0-9]+)$ ]] ||
      die_usage "--discovery: got '$1', allowed host:port, several separated by ';'"
    check_port "--discovery $entry" "${BASH_REMATCH[2]}"
    seen=1
  done
  ((seen)) || die_usage "--discovery: got '$1', allowed host:port, several separated by ';'"
}

# find_program <override variable> <name> [path under build/]: prints the program's path.
# SKYLINK_BIN holds Skylink's programs (those with a path under build/), not Fast DDS's.
find_program() {
  local override=${!1:-} name=$2 in_build=${3:-} path
  if [[ -n $override ]]; then
    [[ -x $override ]] || { echo "$me: $1=$override is not an executable file" >&2; exit 127; }
    echo "$override"
    return
  fi
  if [[ -n $in_build && -n ${SKYLINK_BIN:-} ]]; then
    path="$SKYLINK_BIN/$name"
    [[ -x $path ]] || { echo "$me: SKYLINK_BIN=$SKYLINK_BIN holds no executable $name" >&2; exit 127; }
    echo "$path"
    return
  fi
  if path=$(command -v "$name"); then
    echo "$path"
    return
  fi
  if [[ -n $in_build && -x $repo_root/build/$in_build ]]; then
    echo "$repo_root/build/$in_build"
    return
  fi
  if [[ -n $in_build ]]; then
    echo "$me: $name not found: set SKYLINK_BIN or $1, put it on PATH, or build it" \
      "(scripts/build.sh $name)" >&2
  else
    echo "$me: $name not found: set $1 or install it (Debian package fastdds-tools)" >&2
  fi
  exit 127
}

# run <program> <args...>: prints the command line and execs it (or only prints it).
run() {
  local line
  printf -v line ' %q' "$@"
  if [[ -n ${ROS_DISCOVERY_SERVER:-} ]]; then
    echo "$me: role=$role: ROS_DISCOVERY_SERVER=$ROS_DISCOVERY_SERVER exec$line" >&2
  else
    echo "$me: role=$role: exec$line" >&2
  fi
  ((dry_run)) && exit 0
  exec "$@"
}

dry_run=0
if [[ ${1:-} == --dry-run ]]; then
  dry_run=1
  shift
fi
(($# >= 1)) || die_usage "no role given; roles: discovery, shard, agents, health"
role=$1
shift
case "$role" in
-h | --help | help)
  usage
  exit 0
  ;;
discovery | shard | agents | health) ;;
*) die_usage "unknown role '$role'; roles: discovery, shard, agents, health" ;;
esac

ip=${SKYLINK_DISCOVERY_IP:-0.0.0.0}
port=${SKYLINK_DISCOVERY_PORT:-11811}
shard=${SKYLINK_SHARD:-}
service_config=${SKYLINK_SERVICE_CONFIG:-}
uavs=${SKYLINK_UAVS:-}
discovery=${SKYLINK_DISCOVERY:-}
security_dir=${SKYLINK_SECURITY_DIR:-}
security_identity=${SKYLINK_SECURITY_IDENTITY:-}
metrics=${SKYLINK_METRICS:-}
udp_only=0
is_true "${SKYLINK_UDP_ONLY:-}" && udp_only=1
extra=()

# Options of each role; an option of another role is an error, not silently ignored.
while (($# > 0)); do
  case "$role:$1" in
  discovery:--ip) need_value "$1" $# && ip=$2 && shift ;;
  discovery:--port) need_value "$1" $# && port=$2 && shift ;;
  shard:--shard) need_value "$1" $# && shard=$2 && shift ;;
  shard:--service-config) need_value "$1" $# && service_config=$2 && shift ;;
  agents:--uavs) need_value "$1" $# && uavs=$2 && shift ;;
  shard:--discovery | agents:--discovery) need_value "$1" $# && discovery=$2 && shift ;;
  shard:--udp-only | agents:--udp-only) udp_only=1 ;;
  shard:--metrics | health:--metrics) need_value "$1" $# && metrics=$2 && shift ;;
  shard:--security-dir | agents:--security-dir) need_value "$1" $# && security_dir=$2 && shift ;;
  shard:--security-identity | agents:--security-identity)
    need_value "$1" $# && security_identity=$2 && shift
    ;;
  *:--)
    shift
    extra=("$@")
    break
    ;;
  *:-h | *:--help)
    usage
    exit 0
    ;;
  *) die_usage "role $role: unknown option '$1'" ;;
  esac
  shift
done

# DDS Security: the programs check the files themselves and refuse bad ones (exit 2).
if [[ -n $security_identity && -z $security_dir ]]; then
  die_usage "--security-identity needs --security-dir (SKYLINK_SECURITY_DIR)"
fi
if [[ -n $security_dir ]]; then
  [[ -d $security_dir ]] ||
    die_usage "--security-dir: got '$security_dir', allowed a folder made by scripts/make-pki.sh"
  # Fast DDS 2.9 gives a secured participant a GUID prefix derived from its certificate, so a
  # Discovery Server is not found under its well-known prefix, and it cannot relay secured
  # discovery (secured Discovery Servers came with Fast DDS 2.10).
  [[ -z $discovery ]] ||
    die_usage "--discovery with --security-dir: Fast DDS 2.9 cannot authenticate through a" \
      "Discovery Server; leave SKYLINK_DISCOVERY empty (simple discovery) or list the hosts" \
      "as initial peers in the QoS profile (docs/deploy.md, \"Security\")"
  security_args=(--security-dir "$security_dir")
  [[ -n $security_identity ]] && security_args+=(--security-identity "$security_identity")
else
  security_args=()
fi

# The server itself is no client: the variable is for the shards and agents only.
if [[ $role != discovery && -n $discovery ]]; then
  check_discovery "$discovery"
  export ROS_DISCOVERY_SERVER=$discovery
fi

case "$role" in
discovery)
  [[ -n $ip ]] || die_usage "--ip: got '', allowed an address or host name"
  check_port "--port" "$port"
  port=$((10#$port))
  program=$(find_program SKYLINK_DISCOVERY_SERVER_BIN fast-discovery-server)
  # fast-discovery-server itself, not the `fastdds discovery` wrapper: the wrapper is a
  # Python script that runs the server as a child and would not pass SIGTERM on.
  run "$program" -i 0 -l "$ip" -p "$port"
  ;;
shard)
  [[ -n $shard || -n $service_config ]] ||
    die_usage "role shard needs --shard IDS (e.g. 1-5000) or --service-config FILE"
  program=$(find_program SKYLINK_NETSVC_BIN skylink-netsvc services/netsvc/skylink-netsvc)
  read -r -a env_args <<<"${SKYLINK_NETSVC_ARGS:-}"
  args=()
  [[ -n $service_config ]] && args+=(--service-config "$service_config")
  [[ -n $shard ]] && args+=(--shard "$shard")
  ((udp_only)) && args+=(--udp-only)
  [[ -n $metrics ]] && args+=(--metrics "$metrics")
  args+=("${security_args[@]}" "${env_args[@]}" "${extra[@]}")
  if [[ -z $shard ]]; then
    # Only a file: it must name the shard's ids, else this instance would serve every
    # uav_id and overlap the other shards. The program itself reads the file.
    if ! effective=$("$program" "${args[@]}" --print-config 2>&1); then
      echo "$effective" >&2
      die_usage "role shard: $service_config was refused (above)"
    fi
    grep -qE '^  shard_uav_ids: *"?[0-9]' <<<"$effective" ||
      die_usage "role shard: $service_config sets no service.shard_uav_ids; a shard must" \
        "name its uav_ids (or give --shard)"
  fi
  run "$program" "${args[@]}"
  ;;
agents)
  [[ -n $uavs ]] || die_usage "role agents needs --uavs IDS (e.g. 1-500)"
  read -r -a env_args <<<"${SKYLINK_AGENT_ARGS:-}"
  args=(--uavs "$uavs")
  ((udp_only)) && args+=(--udp-only)
  args+=("${security_args[@]}" "${env_args[@]}" "${extra[@]}")
  # skylink-agent needs --out, the folder of its UAVs' results; there is no good default (a
  # service's working folder may not be writable, and two processes must not share one), so
  # the launcher names what is missing instead of starting a program that refuses to run.
  # --help and --version need no folder.
  has_out=0
  for arg in "${args[@]}"; do
    case "$arg" in
    --out | --out=* | -h | --help | --version) has_out=1 ;;
    esac
  done
  ((has_out)) ||
    die_usage "role agents needs the agents' output folder: add '-- --out DIR'" \
      "(or --out DIR in SKYLINK_AGENT_ARGS)"
  program=$(find_program SKYLINK_AGENT_BIN skylink-agent clients/agent/skylink-agent)
  run "$program" "${args[@]}"
  ;;
health)
  if [[ -z $metrics ]]; then
    kill -0 1 2>/dev/null || { echo "$me: health: PID 1 is gone" >&2; exit 1; }
    exit 0
  fi
  [[ $metrics =~ ^(.+):([0-9]{1,5})$ ]] ||
    die_usage "--metrics: got '$metrics', allowed HOST:PORT"
  host=${BASH_REMATCH[1]} metrics_port=${BASH_REMATCH[2]}
  [[ $host == 0.0.0.0 ]] && host=127.0.0.1
  # No curl in the image: bash's /dev/tcp, one HTTP/1.0 GET, 5 s at most. The inner script
  # takes host and port as its $0 and $1.
  # shellcheck disable=SC2016
  if ! answer=$(timeout 5 bash -c 'exec 3<>"/dev/tcp/$0/$1" && printf "GET /metrics HTTP/1.0\r\n\r\n" >&3 && cat <&3' \
    "$host" "$metrics_port" 2>&1); then
    echo "$me: health: no answer from http://$host:$metrics_port/metrics" >&2
    exit 1
  fi
  grep -q '^skylink_uavs{' <<<"$answer" || {
    echo "$me: health: http://$host:$metrics_port/metrics answered without the service's series" >&2
    exit 1
  }
  ;;
esac
