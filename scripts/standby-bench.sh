#!/usr/bin/env bash
# What a service failure costs the fleet (docs/performance.md, "When the service dies"):
# skylink-netsvc and UAVS UAVs over PROCS skylink-agent processes, lock-step, on the paper's
# scenario (200 segments a mission), in one of five modes per run:
#   plain     one service; the fleet's throughput and the agents' peak memory
#   keep      the same with the commands kept (agents --keep-commands, service --resume):
#             what being able to resume costs, with no standby
#   standby   keep with skylink-netsvc --standby beside it: throughput with a standby that
#             can take every flight over (without kept commands a standby that matched an
#             agent's command writer late misses its first commands and drops its flights)
#   takeover  primary and standby; the primary SIGKILLed KILL_S after the agents start: the
#             longest wait for a KPI of each agent process (fleet.json)
#   restart   one service SIGKILLed KILL_S after the agents start and a new one started
#             RESTART_S later: the longest wait, and the resume time (that wait less the time
#             from the kill to the new service's "active" line)
#             (and replayed_per_uav, the segments flown before the kill)
# Each mode runs REPS times, the modes taking turns. One line per run, then medians. A run
# with a standby ends in standby_failed=N, the flights the standby could not follow (its
# "failed" count); N > 0 also prints STANDBY-MISSED.
#   bash scripts/standby-bench.sh BUILD [REPS]
# Environment: UAVS (1000), PROCS (4), KILL_S (3), RESTART_S (6), MODES ("plain keep
# standby takeover restart"), QOS_FILE (a profiles XML for every process, e.g. one without
# the kept command history, to compare the agents' memory). Outputs in out/standby-bench/.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:?usage: $0 BUILD [REPS]}
reps=${2:-3}
uavs=${UAVS:-1000}
procs=${PROCS:-4}
kill_s=${KILL_S:-3}
restart_s=${RESTART_S:-6}
modes=${MODES:-plain keep standby takeover restart}
netsvc=$build/services/netsvc/skylink-netsvc
agent=$build/clients/agent/skylink-agent
out=out/standby-bench
segments=200
qos=()
[[ -n ${QOS_FILE:-} ]] && qos=(--qos-file "$QOS_FILE")
mkdir -p "$out"

now_s() { date +%s.%N; }
wait_line() { # file text seconds
  local deadline=$((SECONDS + $3))
  until grep -q -- "$2" "$1" 2>/dev/null; do
    ((SECONDS < deadline)) || {
      echo "$0: no '$2' in $1 within $3 s" >&2
      exit 1
    }
    sleep 0.05
  done
}
# The peak RSS (VmHWM, KiB) of a live process; 0 once it is gone.
hwm_kib() { sed -nE 's/^VmHWM:\s+([0-9]+) kB/\1/p' "/proc/$1/status" 2>/dev/null || echo 0; }

start_service() { # log [flags]
  local log=$1
  shift
  "$netsvc" --domain "$domain" --max-uavs "$uavs" --summary-period 1 "${qos[@]}" "${resume[@]}" \
    "$@" >"$log" 2>&1 &
  echo $!
}

run() { # mode index
  local mode=$1 dir="$out/$1-$2"
  rm -rf "$dir"
  mkdir -p "$dir"
  domain=$((100 + ($$ + $2) % 100))
  local primary standby="" t_kill="" t_active="" keep=()
  resume=()
  # A flight is taken over where it is only with kept commands (docs/dds.md).
  if [[ $mode != plain ]]; then
    keep=(--keep-commands)
    resume=(--resume)
  fi
  primary=$(start_service "$dir/primary.log")
  wait_line "$dir/primary.log" "ready: domain=" 120
  if [[ $mode == standby || $mode == takeover ]]; then
    standby=$(start_service "$dir/standby.log" --standby)
    wait_line "$dir/standby.log" "ready: domain=" 120
    sleep 2.5 # the standby's grace: it has seen the primary speak
  fi
  local pids=() per=$((uavs / procs)) t0 t1 i
  t0=$(now_s)
  for ((i = 0; i < procs; ++i)); do
    "$agent" --domain "$domain" --uavs "$((i * per + 1))-$(((i + 1) * per))" \
      --out "$dir/agents-$i" --timeout-s 60 "${keep[@]}" >"$dir/agents-$i.log" 2>&1 &
    pids+=($!)
  done
  local peak=0
  if [[ $mode == takeover || $mode == restart ]]; then
    sleep "$kill_s"
    kill -KILL "$primary"
    t_kill=$(now_s)
    if [[ $mode == restart ]]; then
      sleep "$restart_s"
      primary=$(start_service "$dir/primary-again.log")
      wait_line "$dir/primary-again.log" "active: serving" 120
      t_active=$(now_s)
    fi
  fi
  local running=1
  while ((running)); do
    running=0
    for p in "${pids[@]}"; do
      if kill -0 "$p" 2>/dev/null; then
        running=1
        local h
        h=$(hwm_kib "$p")
        ((h > peak)) && peak=$h
      fi
    done
    sleep 0.2
  done
  t1=$(now_s)
  local failed=0
  for p in "${pids[@]}"; do wait "$p" || failed=1; done
  kill -TERM "$primary" 2>/dev/null || true
  [[ -n $standby ]] && kill -TERM "$standby" 2>/dev/null
  wait 2>/dev/null || true
  local gaps replayed="" standby_failed=""
  # The flights the standby could not follow, from its last summary line.
  [[ -n $standby ]] && standby_failed=$(sed -nE \
    's/.*since start: done=[0-9]+ expired=[0-9]+ failed=([0-9]+).*/\1/p' "$dir/standby.log" |
    tail -1)
  # The commands the restarted service replayed: the segments flown before the kill.
  [[ $mode == restart ]] && replayed=$(sed -nE 's/.* resumed replayed=([0-9]+) .*/\1/p' \
    "$dir/primary-again.log" | tail -1)
  gaps=$(for ((i = 0; i < procs; ++i)); do
    grep -A 1 '"longest_kpi_gap"' "$dir/agents-$i/fleet.json" | sed -nE 's/^ *"s": ([0-9.e+-]+),?$/\1/p'
  done | tr '\n' ' ')
  awk -v mode="$mode" -v t0="$t0" -v t1="$t1" -v tk="$t_kill" -v ta="$t_active" \
    -v n="$uavs" -v seg="$segments" -v peak="$peak" -v per="$per" -v gaps="$gaps" \
    -v failed="$failed" -v replayed="$replayed" -v sf="$standby_failed" 'BEGIN {
      wall = t1 - t0; g = split(gaps, gap, " "); longest = 0
      for (i = 1; i <= g; ++i) if (gap[i] > longest) longest = gap[i]
      printf "%s wall_s=%.2f seg_per_s=%.0f agent_peak_kib_per_uav=%.2f longest_gaps_s=%s", \
        mode, wall, n * seg / wall, peak / per, gaps
      if (ta != "") printf " down_s=%.3f resume_s=%.3f", ta - tk, longest - (ta - tk)
      if (replayed != "") printf " replayed_per_uav=%.1f", replayed / n
      if (sf != "") printf " standby_failed=%d%s", sf, (sf > 0 ? " STANDBY-MISSED" : "")
      if (failed) printf " AGENT-FAILED"
      printf "\n"
    }' | tee -a "$out/runs.txt"
}

: >"$out/runs.txt"
for r in $(seq 1 "$reps"); do
  for m in $modes; do run "$m" "$r"; done
done
echo "medians:"
for m in $modes; do
  grep "^$m " "$out/runs.txt" | awk -v m="$m" '{
      for (i = 2; i <= NF; ++i) { split($i, kv, "="); if (kv[1] == "seg_per_s") t[NR] = kv[2]
        if (kv[1] == "agent_peak_kib_per_uav") k[NR] = kv[2]; if (kv[1] == "resume_s") r[NR] = kv[2] }
      # The longest gaps: the value of longest_gaps_s= and the bare numbers after it.
      for (i = 2; i <= NF; ++i) {
        v = $i; sub(/^longest_gaps_s=/, "", v); if (v ~ /^[0-9.]+$/) gap[++ng] = v }
      n = NR }
    function median(a, c,   i, j, tmp) { for (i = 1; i <= c; ++i) for (j = i + 1; j <= c; ++j)
        if (a[j] < a[i]) { tmp = a[i]; a[i] = a[j]; a[j] = tmp }
      return c % 2 ? a[(c + 1) / 2] : (a[c / 2] + a[c / 2 + 1]) / 2 }
    END { printf "%s: seg_per_s=%.0f agent_peak_kib_per_uav=%.2f", m, median(t, n), median(k, n)
      if (ng) { printf " gap_p50_s=%.3f gap_max_s=%.3f (%d agents)", median(gap, ng), gap[ng], ng }
      if (length(r)) printf " resume_p50_s=%.3f", median(r, n)
      printf "\n" }'
done
