#!/usr/bin/env bash
# Two test hosts (network namespaces joined by veth pairs and a bridge, no default route, no
# multicast: the static_peers profile of config/dds/profiles.xml with the hosts' addresses), a
# reliable event stream (/operator/gesture, 5 Hz) from host A to host B, and a 3 s link outage
# of host A (its interface down: the carrier is lost). Measured: the time from the link's return
# to the first event arriving on B, and whether every event arrived. Ends with one JSON line.
# Needs root (network namespaces); exit 77 (skipped) without.
#   link_outage.sh BILATERAL_TOPIC PROFILES_XML [MAX_RECOVERY_S]
set -uo pipefail
topic="$1" profiles="$2" max_recovery="${3:-0.2}"
if [ "$(id -u)" != 0 ] || ! command -v ip >/dev/null || ! ip netns add "bl_probe_$$" 2>/dev/null; then
  echo "SKIPPED: network namespaces need root and iproute2"
  exit 77
fi
ip netns del "bl_probe_$$"
tag=$$ a="bl_a_$tag" b="bl_b_$tag" br="bl_br_$tag" dir="$(mktemp -d)"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null; done
  for n in "$a" "$b" "$br"; do ip netns del "$n" 2>/dev/null; done
  rm -rf "$dir"
}
trap cleanup EXIT
now() { date +%s.%N; }
# The hosts and the bridge between them (addresses only inside the namespaces).
ip netns add "$a" && ip netns add "$b" && ip netns add "$br" || { echo "cannot create namespaces"; exit 1; }
ip -n "$br" link add br0 type bridge && ip -n "$br" link set br0 up
k=1
for h in "$a" "$b"; do
  ip link add "veth$k$tag" type veth peer name "port$k$tag"
  ip link set "veth$k$tag" netns "$h" && ip link set "port$k$tag" netns "$br"
  ip -n "$br" link set "port$k$tag" master br0 && ip -n "$br" link set "port$k$tag" up
  ip -n "$h" addr add "10.77.0.$k/24" dev "veth$k$tag" && ip -n "$h" link set "veth$k$tag" up && ip -n "$h" link set lo up
  k=$((k + 1))
done
# The shipped static_peers profile with the test hosts as its peers.
python3 - "$profiles" "$dir/profiles.xml" <<'PY' || { echo "cannot derive the profiles"; exit 1; }
import sys, xml.etree.ElementTree as ET
ns = "http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles"
ET.register_namespace("", ns)
tree = ET.parse(sys.argv[1])
q = lambda tag: "{%s}%s" % (ns, tag)
done = False
for p in tree.getroot().iter(q("participant")):
    if p.get("profile_name") != "static_peers":
        continue
    peers = p.find(".//" + q("initialPeersList"))
    for loc in list(peers):
        peers.remove(loc)
    for addr in ("10.77.0.1", "10.77.0.2"):
        loc = ET.SubElement(peers, q("locator"))
        ET.SubElement(ET.SubElement(loc, q("udpv4")), q("address")).text = addr
    done = True
if not done:
    sys.exit("no static_peers profile in " + sys.argv[1])
tree.write(sys.argv[2], xml_declaration=True, encoding="UTF-8")
PY
dds=(--profile static_peers --profiles-file "$dir/profiles.xml")
# B: every event with its arrival time.
ip netns exec "$b" timeout 40 "$topic" echo /operator/gesture --json --count 60 --timeout 35 "${dds[@]}" 2>"$dir/echo.err" |
  while IFS= read -r line; do printf '%s %s\n' "$(now)" "$line"; done > "$dir/arrivals" &
pids+=($!)
# A: 60 events at 5 Hz (12 s); it waits for B to match before the first.
ip netns exec "$a" timeout 40 "$topic" pub /operator/gesture '{gesture: 1, source: outage_test}' --count 60 --rate 5 \
  "${dds[@]}" > "$dir/pub.log" 2>&1 &
pub=$!
pids+=("$pub")
arrived() { wc -l < "$dir/arrivals"; }
for _ in $(seq 100); do [ "$(arrived)" -ge 5 ] && break; sleep 0.1; done
[ "$(arrived)" -ge 5 ] || { echo "no events across the bridge:"; cat "$dir/echo.err" "$dir/pub.log"; exit 1; }
# The outage: host A's link down for 3 s (the stimulus), then back.
ip -n "$a" link set "veth1$tag" down
sleep 3
up=$(now)
ip -n "$a" link set "veth1$tag" up
before=$(awk -v t="$up" '$1 <= t' "$dir/arrivals" | wc -l)
for _ in $(seq 50); do [ "$(awk -v t="$up" '$1 > t' "$dir/arrivals" | wc -l)" -ge 1 ] && break; sleep 0.1; done
first=$(awk -v t="$up" '$1 > t {print $1; exit}' "$dir/arrivals")
wait "$pub" 2>/dev/null
for _ in $(seq 100); do [ "$(arrived)" -ge 60 ] && break; sleep 0.1; done
received=$(arrived)
recovery=$(python3 -c "print('%.3f' % (float('${first:-inf}') - $up))")
echo "{\"published\":60,\"received\":$received,\"before_return\":$before,\"recovery_s\":$recovery,\"max_recovery_s\":$max_recovery}"
ok=$(python3 -c "print(int($received == 60 and float('$recovery') < $max_recovery))")
[ "$ok" = 1 ]
