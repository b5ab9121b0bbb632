#!/usr/bin/env bash
# Two test hosts (launch_scripts/lib/test_hosts.sh: network namespaces, veth pairs, a bridge, no default route, no
# multicast: the static_peers profile of config/dds/profiles.xml with the hosts' addresses).
# From host 1 to host 2: a reliable event stream (/operator/gesture, 5 Hz), then a 3 s link
# outage of host 1 (its bridge port down: the carrier is lost). Measured: the time from the
# link's return to the first event arriving on host 2, whether every event arrived, and the
# publisher's longest write() (a write must not block a control loop: without the profile's
# non_blocking_send one write per outage blocked 0.84-0.97 s). Ends with one JSON line.
# Needs root (network namespaces); exit 77 (skipped) without.
#   link_outage.sh BILATERAL_TOPIC PROFILES_XML [MAX_RECOVERY_S] [MAX_WRITE_S] [OUTAGE_S]
set -uo pipefail
topic="$1" profiles="$2" max_recovery="${3:-0.2}" max_write="${4:-0.05}" outage="${5:-3}"
source "$(dirname "$0")/../../launch_scripts/lib/test_hosts.sh"
test_hosts_require_root
test_hosts_trap
test_hosts_create 2
dir="$test_hosts_dir"
test_hosts_profiles "$profiles" "$dir/profiles.xml"
now() { date +%s.%N; }
dds=(--profile static_peers --profiles-file "$dir/profiles.xml")
# Host 2: every event with its arrival time.
on_host 2 timeout 40 "$topic" echo /operator/gesture --json --count 60 --timeout 35 "${dds[@]}" 2>"$dir/echo.err" |
  while IFS= read -r line; do printf '%s %s\n' "$(now)" "$line"; done > "$dir/arrivals" &
test_pids+=($!)
# Host 1: 60 events at 5 Hz (12 s); it waits for its reader first.
on_host 1 timeout 40 "$topic" pub /operator/gesture '{gesture: 1, source: outage_test}' --count 60 --rate 5 --json \
  "${dds[@]}" > "$dir/pub.json" 2> "$dir/pub.err" &
pub=$!
test_pids+=("$pub")
arrived() { wc -l < "$dir/arrivals"; }
for _ in $(seq 100); do [ "$(arrived)" -ge 5 ] && break; sleep 0.1; done
[ "$(arrived)" -ge 5 ] || { echo "no events across the bridge:"; cat "$dir/echo.err" "$dir/pub.err"; exit 1; }
# The outage: host 1's link down for 3 s (the stimulus), then back.
test_hosts_set_link 1 down
sleep "$outage"
up=$(now)
test_hosts_set_link 1 up
before=$(awk -v t="$up" '$1 <= t' "$dir/arrivals" | wc -l)
for _ in $(seq 50); do [ "$(awk -v t="$up" '$1 > t' "$dir/arrivals" | wc -l)" -ge 1 ] && break; sleep 0.1; done
first=$(awk -v t="$up" '$1 > t {print $1; exit}' "$dir/arrivals")
wait "$pub" 2>/dev/null
for _ in $(seq 100); do [ "$(arrived)" -ge 60 ] && break; sleep 0.1; done
received=$(arrived)
python3 - "$received" "${first:-inf}" "$up" "$before" "$max_recovery" "$max_write" "$dir/pub.json" "$outage" <<'PY'
import json, sys
received, first, up, before, max_recovery, max_write = int(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4]), float(sys.argv[5]), float(sys.argv[6])
def summary(path):
    try:
        return json.loads(open(path).read().strip().splitlines()[-1])
    except Exception:
        return {"write_max_s": float("inf"), "failed": -1}
events = summary(sys.argv[7])
recovery = first - up
print(json.dumps({"outage_s": float(sys.argv[8]), "published": 60, "received": received, "before_return": before, "recovery_s": round(recovery, 3),
                  "max_recovery_s": max_recovery, "write_max_s": events["write_max_s"],
                  "failed_writes": events.get("failed"), "max_write_s": max_write}))
ok = received == 60 and recovery < max_recovery and events["write_max_s"] < max_write and events.get("failed") == 0
sys.exit(0 if ok else 1)
PY
