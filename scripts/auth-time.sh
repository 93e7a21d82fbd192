#!/usr/bin/env bash
# Time to join a skylink-netsvc, secured against unsecured: N skylink-agent processes (one UAV
# each, a 2-segment mission) start at once; each one's join time is from its start to its log
# line "registered, waiting for the service", which it writes once the service's readers are
# matched (discovery, and with security the authentication handshake, permissions and key
# exchange). Prints the median and the maximum over the N agents, per run and variant, REPS
# runs (default 3), taking turns.
#   bash scripts/auth-time.sh BUILD_DIR N
# PKI=DIR uses that make-pki.sh folder (default: one made in out/auth-time/pki);
# VARIANTS="secured" runs one variant. Outputs in out/auth-time/.
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -eq 2 ] || {
  echo "usage: $0 BUILD_DIR N" >&2
  exit 2
}
build=$1 n=$2
reps=${REPS:-3}
out=out/auth-time
netsvc="$build/services/netsvc/skylink-netsvc"
agent="$build/clients/agent/skylink-agent"
scenario=tests/e2e/config/e2e.yaml
mkdir -p "$out"
pki=${PKI:-$out/pki}
[ -e "$pki/identity_ca.pem" ] || bash scripts/make-pki.sh --out "$pki" >/dev/null
domain=$(($$ % 200 + 20))

one_run() { # variant run
  local variant=$1 run=$2 dir="$out/$1-$2" security=() svc pids=() i
  [ "$variant" = secured ] && security=(--security-dir "$pki")
  rm -rf "$dir" && mkdir -p "$dir"
  "$netsvc" --config "$scenario" --domain "$domain" --summary-period 0 "${security[@]}" \
    >"$dir/netsvc.log" 2>&1 &
  svc=$!
  until grep -q "ready: domain" "$dir/netsvc.log"; do sleep 0.05; done
  for i in $(seq 1 "$n"); do
    (
      start=$(date +%s.%N)
      "$agent" --config "$scenario" --domain "$domain" --uavs "$i" --out "$dir/a$i" \
        --timeout-s 60 "${security[@]}" 2>&1 | while IFS= read -r line; do
        case $line in
        *"registered, waiting for the service"*) echo "$(date +%s.%N) $start" >"$dir/a$i.join" ;;
        esac
      done
    ) &
    pids+=($!)
  done
  wait "${pids[@]}" || true
  kill "$svc"
  for _ in $(seq 300); do kill -0 "$svc" 2>/dev/null || break; sleep 0.1; done
  if kill -0 "$svc" 2>/dev/null; then
    echo "$variant run $run: the service did not stop within 30 s of SIGTERM; killed"
    kill -9 "$svc"
  fi
  wait "$svc" || true
  python3 - "$dir" "$n" "$variant" "$run" <<'PY'
import glob, statistics, sys
d, n, variant, run = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4]
t = []
for f in glob.glob(f"{d}/a*.join"):
    end, start = map(float, open(f).read().split())
    t.append(end - start)
if len(t) < n:
    print(f"{variant} run {run}: only {len(t)} of {n} agents joined")
if t:
    print(f"{variant} run {run}: {len(t)} agents, join median {statistics.median(t):.3f} s, "
          f"max {max(t):.3f} s")
PY
}

for r in $(seq 1 "$reps"); do
  for variant in ${VARIANTS:-plain secured}; do
    one_run "$variant" "$r"
  done
done
