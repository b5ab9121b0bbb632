#!/usr/bin/env bash
# CPU share and resident memory of every component during the door experiment at nominal
# rates (docs/performance.md). Samples /proc/PID/stat and /proc/PID/status of the processes the
# run started (read from its pids.txt) over a window in the middle of the flight.
#   launch_scripts/bench_components.sh [--window SECONDS] [DOOR_EXPERIMENT_OPTIONS...]
# Every other option goes to door_experiment.sh (e.g. --secure KEYSTORE --secure-encrypt).
set -uo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
window=8
pass=()
while [ $# -gt 0 ]; do
  case "$1" in
    --window) window="${2:?--window needs seconds}"; shift ;;
    -h|--help) sed -n '2,6p' "$0"; exit 0 ;;
    *) pass+=("$1") ;;
  esac
  shift
done
out="$(mktemp -d)"
"$root/launch_scripts/door_experiment.sh" --out "$out" "${pass[@]}" > "$out/run.txt" 2>&1 &
run=$!
trap 'kill -TERM $run 2>/dev/null; wait $run 2>/dev/null' EXIT
for _ in $(seq 1 50); do [ -s "$out/pids.txt" ] && [ "$(wc -l < "$out/pids.txt")" -ge 8 ] && break; sleep 0.1; done
sleep 3
hz=$(getconf CLK_TCK)
declare -A t0
while read -r name pid; do t0[$name]=$(awk '{print $14 + $15}' "/proc/$pid/stat" 2>/dev/null); done < "$out/pids.txt"
sleep "$window"
printf '%-22s %8s %10s\n' component "cpu_%" "rss_MiB"
while read -r name pid; do
  t1=$(awk '{print $14 + $15}' "/proc/$pid/stat" 2>/dev/null) || continue
  rss=$(awk '/VmRSS/ {print $2}' "/proc/$pid/status")
  awk -v n="$name" -v a="${t0[$name]}" -v b="$t1" -v hz="$hz" -v w="$window" -v r="$rss" \
    'BEGIN { printf "%-22s %8.2f %10.1f\n", n, 100 * (b - a) / hz / w, r / 1024 }'
done < "$out/pids.txt"
wait $run
tail -n 1 "$out/run.txt"
