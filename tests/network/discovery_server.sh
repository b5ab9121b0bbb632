#!/usr/bin/env bash
# The Discovery Server killed and restarted mid-run, on three test hosts (launch_scripts/lib/test_hosts.sh: network
# namespaces, veth pairs, a bridge, no default route, no multicast). Server id 0 on host 1,
# server id 1 (the backup of the shipped discovery_client profile) on host 2, both started with
# -b (a restarted server restores its state from its file); every participant is a client of
# both. A reliable event stream (/operator/gesture, 5 Hz, 100 events) runs from host 1 to a
# reader on host 3. Then server 0 is killed (by PID); a participant that joins while it is down
# must get events (no participant starves); server 0 is restarted; a participant that joins
# after the restart must get events too; the first reader must get all 100. Measured: each late
# joiner's time from its start to its first event. Ends with one JSON line.
# Without the second server a joiner waited 16 s after the restart (measured with Fast DDS
# 2.9.1); a profile with one server fails here.
# Needs root and fast-discovery-server (fastdds-tools); exit 77 (skipped) without.
#   discovery_server.sh BILATERAL_TOPIC PROFILES_XML [MAX_JOIN_S]
set -uo pipefail
topic="$1" profiles="$2" max_join="${3:-3}"
source "$(dirname "$0")/../../launch_scripts/lib/test_hosts.sh"
test_hosts_require_root
test_hosts_trap
server_bin="$(command -v fast-discovery-server || true)"
[ -n "$server_bin" ] || { echo "SKIPPED: fast-discovery-server (fastdds-tools) is not installed"; exit 77; }
test_hosts_create 3
dir="$test_hosts_dir"
test_hosts_profiles "$profiles" "$dir/profiles.xml"
dds=(--profile discovery_client --profiles-file "$dir/profiles.xml")
now() { date +%s.%N; }
# A server: its state file in its own directory (-b writes it to the working directory).
start_server() {  # host id port
  mkdir -p "$dir/server$2"
  (cd "$dir/server$2" && exec ip netns exec "${test_host[$1]}" "$server_bin" -i "$2" -l "10.77.0.$1" -p "$3" -b \
    > "$dir/server$2.log" 2>&1) &
  server_pid=$!
  test_pids+=("$server_pid")
}
start_server 1 0 11811
server0=$server_pid
start_server 2 1 11812
# A reader: every event with its arrival time.
start_reader() {  # name count
  on_host 3 timeout 60 "$topic" echo /operator/gesture --json --count "$2" --timeout 50 "${dds[@]}" 2>"$dir/$1.err" |
    while IFS= read -r line; do printf '%s %s\n' "$(now)" "$line"; done > "$dir/$1" &
  test_pids+=($!)
}
count() { wc -l < "$dir/$1"; }
wait_for() {  # name n tries
  for _ in $(seq "$3"); do [ "$(count "$1")" -ge "$2" ] && return 0; sleep 0.1; done
  return 1
}
start_reader first 100
on_host 1 timeout 60 "$topic" pub /operator/gesture '{gesture: 1, source: discovery_test}' --count 100 --rate 5 \
  --wait-match 10 "${dds[@]}" > "$dir/pub.log" 2>&1 &
pub=$!
test_pids+=("$pub")
wait_for first 5 150 || { echo "no events through the discovery servers:"; cat "$dir/first.err" "$dir/pub.log"; exit 1; }
# Server 0 down (the stimulus); a participant joins meanwhile.
kill -TERM "$server0"
wait "$server0" 2>/dev/null
t_down=$(now)
start_reader during 1
wait_for during 1 "$((${max_join%.*} * 10 + 10))"
during_first=$(awk '{print $1; exit}' "$dir/during")
# Server 0 back after 3 s; another participant joins.
sleep 3
start_server 1 0 11811
t_restart=$(now)
start_reader after 1
wait_for after 1 "$((${max_join%.*} * 10 + 10))"
after_first=$(awk '{print $1; exit}' "$dir/after")
wait "$pub" 2>/dev/null
wait_for first 100 100
python3 - "$(count first)" "${during_first:-inf}" "$t_down" "${after_first:-inf}" "$t_restart" "$max_join" <<'PY'
import json, sys
received, during, t_down, after, t_restart, max_join = int(sys.argv[1]), *map(float, sys.argv[2:7])
during_s, after_s = during - t_down, after - t_restart
print(json.dumps({"published": 100, "received": received, "join_while_down_s": round(during_s, 3),
                  "join_after_restart_s": round(after_s, 3), "max_join_s": max_join}))
sys.exit(0 if received == 100 and during_s < max_join and after_s < max_join else 1)
PY
