#!/usr/bin/env bash
# Test hosts, sourced by the network tests and by run_scenario.sh --test-hosts: network
# namespaces joined by veth pairs and a bridge (in a namespace of its own), addresses
# 10.77.0.K/24 only inside the namespaces, no default route anywhere, so no packet can leave
# them. test_hosts_cleanup stops the processes in test_pids (by PID) and deletes them all;
# test_hosts_trap makes it the EXIT trap (for the tests; run_scenario.sh calls it from its own).
#   test_hosts_require_root          exit 77 (skipped) unless namespaces can be made
#   test_hosts_can_create            true when namespaces can be made (root, iproute2)
#   test_hosts_create N              hosts ${test_host[1..N]} at 10.77.0.1 .. 10.77.0.N
#   test_hosts_port K                host K's port on the bridge (down: its carrier is lost)
#   test_hosts_set_link K up|down    host K's link
#   test_hosts_link K                host K's interface name (inside its namespace)
#   test_hosts_profiles SRC DST      SRC's static_peers profile with the hosts as its peers,
#                                    and its discovery_client profile with servers on hosts 1, 2
#   on_host K CMD ...                CMD inside host K
test_pids=()
test_host=()
test_hosts_tag=$$
test_hosts_arp_retrans_ms="${TEST_HOSTS_ARP_RETRANS_MS:-50}"  # 1000: the kernel's default
test_hosts_dir="$(mktemp -d)"

test_hosts_can_create() {
  [ "$(id -u)" = 0 ] && command -v ip >/dev/null && ip netns add "bl_probe_$$" 2>/dev/null || return 1
  ip netns del "bl_probe_$$"
}
test_hosts_require_root() {
  if ! test_hosts_can_create; then
    echo "SKIPPED: network namespaces need root and iproute2"
    exit 77
  fi
}

test_hosts_cleanup() {
  for p in "${test_pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
  for p in "${test_pids[@]}"; do wait "$p" 2>/dev/null; done
  for n in "${test_host[@]}" "bl_br_$test_hosts_tag"; do ip netns del "$n" 2>/dev/null; done
  rm -rf "$test_hosts_dir"
}
test_hosts_trap() { trap test_hosts_cleanup EXIT; }
test_hosts_port() { echo "port$1$test_hosts_tag"; }
test_hosts_set_link() { ip -n "bl_br_$test_hosts_tag" link set "port$1$test_hosts_tag" "$2"; }

test_hosts_link() { echo "veth$1$test_hosts_tag"; }

test_hosts_create() {
  local n="$1" br="bl_br_$test_hosts_tag" k
  ip netns add "$br" || { echo "cannot create namespaces"; exit 1; }
  ip -n "$br" link add br0 type bridge && ip -n "$br" link set br0 up
  for k in $(seq "$n"); do
    test_host[$k]="bl_h${k}_$test_hosts_tag"
    ip netns add "${test_host[$k]}" || { echo "cannot create namespaces"; exit 1; }
    ip link add "veth$k$test_hosts_tag" type veth peer name "port$k$test_hosts_tag"
    ip link set "veth$k$test_hosts_tag" netns "${test_host[$k]}" && ip link set "port$k$test_hosts_tag" netns "$br"
    ip -n "$br" link set "port$k$test_hosts_tag" master br0 && ip -n "$br" link set "port$k$test_hosts_tag" up
    ip -n "${test_host[$k]}" addr add "10.77.0.$k/24" dev "veth$k$test_hosts_tag"
    ip -n "${test_host[$k]}" link set "veth$k$test_hosts_tag" up && ip -n "${test_host[$k]}" link set lo up
    # The address resolution retried every 50 ms, not the kernel's 1 s (docs/deployment.md,
    # "After a link outage"): else a returning link waits up to 1 s for the next ARP try.
    ip netns exec "${test_host[$k]}" sysctl -qw "net.ipv4.neigh.veth$k$test_hosts_tag.retrans_time_ms=$test_hosts_arp_retrans_ms"
  done
}

on_host() {
  local k="$1"
  shift
  ip netns exec "${test_host[$k]}" "$@"
}

test_hosts_profiles() {
  python3 - "$1" "$2" "${#test_host[@]}" <<'PY' || { echo "cannot derive the profiles from $1"; exit 1; }
import sys, xml.etree.ElementTree as ET
ns = "http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles"
ET.register_namespace("", ns)
tree = ET.parse(sys.argv[1])
q = lambda tag: "{%s}%s" % (ns, tag)
hosts = ["10.77.0.%d" % k for k in range(1, int(sys.argv[3]) + 1)]
found = set()
for p in tree.getroot().iter(q("participant")):
    name = p.get("profile_name")
    if name == "static_peers":
        peers = p.find(".//" + q("initialPeersList"))
        for loc in list(peers):
            peers.remove(loc)
        for addr in hosts:
            loc = ET.SubElement(peers, q("locator"))
            ET.SubElement(ET.SubElement(loc, q("udpv4")), q("address")).text = addr
        found.add(name)
    elif name == "discovery_client":
        # The servers' addresses: the first on host 1, the backup on host 2.
        servers = p.findall(".//" + q("RemoteServer"))
        for server, addr in zip(servers, hosts):
            server.find(".//" + q("address")).text = addr
        found.add(name)
missing = {"static_peers", "discovery_client"} - found
if missing:
    sys.exit("no %s profile in %s" % (", ".join(sorted(missing)), sys.argv[1]))
tree.write(sys.argv[2], xml_declaration=True, encoding="UTF-8")
PY
}
