#!/usr/bin/env bash
# 10 % packet loss on one link, between two test hosts (launch_scripts/lib/test_hosts.sh: network namespaces, veth
# pairs, a bridge, no default route, no multicast: the static_peers profile). nftables inside
# host 1 drops 10 % of the packets its interface sends and 10 % of those it receives, at random
# (the kernel here has no netem). 200 reliable events (/operator/gesture, 20 Hz, each stamped
# at its write) from host 1 to host 2. Measured: how many arrived and the delay of each, from
# its stamp to its arrival (the hosts share one clock). Every event must arrive, and the 95th
# percentile delay of the events written once the reader had its first one (both ends
# discovered) stay below 0.2 s (with Fast DDS's default 3 s heartbeat: 5.1 s). Ends with one
# JSON line.
# Needs root and nft (nftables); exit 77 (skipped) without.
#   packet_loss.sh BILATERAL_TOPIC PROFILES_XML [MAX_P95_S]
set -uo pipefail
topic="$1" profiles="$2" max_p95="${3:-0.2}"
source "$(dirname "$0")/../../launch_scripts/lib/test_hosts.sh"
test_hosts_require_root
test_hosts_trap
command -v nft >/dev/null || { echo "SKIPPED: nft (nftables) is not installed"; exit 77; }
test_hosts_create 2
dir="$test_hosts_dir"
test_hosts_profiles "$profiles" "$dir/profiles.xml"
dds=(--profile static_peers --profiles-file "$dir/profiles.xml")
link="$(test_hosts_link 1)"
on_host 1 nft -f - <<NFT || { echo "cannot install the loss rules"; exit 1; }
table inet loss {
  chain out { type filter hook output priority 0; oifname "$link" numgen random mod 100 < 10 counter drop; }
  chain in { type filter hook input priority 0; iifname "$link" numgen random mod 100 < 10 counter drop; }
}
NFT
on_host 2 timeout 60 "$topic" echo /operator/gesture --json --count 200 --timeout 50 "${dds[@]}" 2>"$dir/echo.err" |
  while IFS= read -r line; do printf '%s %s\n' "$(date +%s.%N)" "$line"; done > "$dir/arrivals" &
test_pids+=($!)
echo_pipe=$!
on_host 1 timeout 60 "$topic" pub /operator/gesture '{gesture: 1, source: loss_test}' --stamp --count 200 --rate 20 \
  --wait-match 10 "${dds[@]}" > "$dir/pub.log" 2>&1 &
pub=$!
test_pids+=("$pub")
wait "$pub" 2>/dev/null
for _ in $(seq 100); do [ "$(wc -l < "$dir/arrivals")" -ge 200 ] && break; sleep 0.1; done
dropped=$(on_host 1 nft list table inet loss | grep -o 'packets [0-9]*' | awk '{s += $2} END {print s + 0}')
python3 - "$dir/arrivals" "$max_p95" "$dropped" <<'PY'
import json, sys
# (arrival, stamp) of each event. The delays judged are those of the events written after the
# reader had its first event, i.e. once both ends had discovered each other: under loss, a lost
# discovery message (whose repair waits for the builtin endpoints' own 3 s heartbeat) can hold
# the very first events back (measured: up to 3.0 s, 61 of the 200 events), which is discovery,
# not the event stream; at least half the stream must be judged.
events = []
for line in open(sys.argv[1]):
    arrival, sample = line.split(" ", 1)
    stamp = json.loads(sample)["header"]["stamp"]
    events.append((float(arrival), stamp["sec"] + 1e-9 * stamp["nanosec"]))
first = min(a for a, _ in events) if events else float("inf")
delays = sorted(a - s for a, s in events if s > first)
pct = lambda p: delays[min(len(delays) - 1, int(p * len(delays)))] if delays else float("inf")
max_p95 = float(sys.argv[2])
print(json.dumps({"published": 200, "received": len(events), "judged": len(delays), "packets_dropped": int(sys.argv[3]),
                  "delay_p50_s": round(pct(0.5), 4), "delay_p95_s": round(pct(0.95), 4),
                  "delay_max_s": round(delays[-1], 4) if delays else None,
                  "first_event_delay_s": round(min((a - s for a, s in events), default=float("inf")), 4),
                  "max_p95_s": max_p95}))
sys.exit(0 if len(events) == 200 and len(delays) >= 100 and pct(0.95) < max_p95 and int(sys.argv[3]) > 0 else 1)
PY
