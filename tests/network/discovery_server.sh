#!/usr/bin/env bash
# The Discovery Server killed and restarted mid-run, on three test hosts (launch_scripts/lib/test_hosts.sh:
# network namespaces, veth pairs, a bridge, no default route, no multicast). The server (id 0,
# the shipped discovery_client profile's) runs on host 1 as a backup server (-b: it keeps its
# state in a file and restores it when restarted). A reliable event stream (/operator/gesture,
# 5 Hz, 100 events) runs from host 1 to a reader on host 3. Then the server is killed (by PID);
# the matched reader must keep receiving; a participant joins while it is down; the server is
# restarted 3 s later; a second participant joins after the restart. Both joiners must get
# events within 3 s of the restart (no participant starves) and the first reader all 100.
# Measured: each joiner's first event after the restart. Without -b the joiner during the
# outage waited 16 s after the restart (Fast DDS 2.9.1): a server started without -b fails here.
# Ends with one JSON line. Needs root and fast-discovery-server (fastdds-tools); exit 77
# (skipped) without.
#   discovery_server.sh BILATERAL_TOPIC PROFILES_XML [MAX_JOIN_S] [SERVER_FLAGS]
set -uo pipefail
topic="$1" profiles="$2" max_join="${3:-3}" server_flags="${4:--b}"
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
# The server: its state file in its own directory (-b writes it to the working directory).
start_server() {
  mkdir -p "$dir/server"
  (cd "$dir/server" && exec ip netns exec "${test_host[1]}" "$server_bin" -i 0 -l 10.77.0.1 -p 11811 $server_flags \
    >> "$dir/server.log" 2>&1) &
  server=$!
  test_pids+=("$server")
}
start_server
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
# The server down (the stimulus); a participant joins meanwhile.
kill -TERM "$server"
wait "$server" 2>/dev/null
start_reader during 1
when_killed=$(count first)
# The server back after 3 s; another participant joins.
sleep 3
start_server
t_restart=$(now)
start_reader after 1
tries=$((${max_join%.*} * 10 + 10))
wait_for during 1 "$tries"
wait_for after 1 "$tries"
during_first=$(awk '{print $1; exit}' "$dir/during")
after_first=$(awk '{print $1; exit}' "$dir/after")
wait "$pub" 2>/dev/null
wait_for first 100 100
python3 - "$(count first)" "${during_first:-inf}" "${after_first:-inf}" "$t_restart" "$max_join" "$when_killed" <<'PY'
import json, sys
received = int(sys.argv[1])
during, after, t_restart, max_join = map(float, sys.argv[2:6])
during_s, after_s = during - t_restart, after - t_restart
print(json.dumps({"published": 100, "received": received, "received_when_killed": int(sys.argv[6]),
                  "joined_while_down_s_after_restart": round(during_s, 3),
                  "joined_after_restart_s": round(after_s, 3), "max_join_s": max_join}))
sys.exit(0 if received == 100 and during_s < max_join and after_s < max_join else 1)
PY
