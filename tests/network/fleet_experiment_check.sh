#!/usr/bin/env bash
# launch_scripts/fleet_experiment.sh with two UAVs, on four test hosts and then on loopback
# (--local): every UAV reaches its target without contact, the fleet's JSON totals its UAVs'
# lines, and the namespaces keep the UAVs apart on the one DDS domain: each UAV's setpoint
# selector and mission monitor read /uav/state from exactly one writer, its own uav_sim (two,
# if the namespaces leaked). The loopback run also starts the fleet's one GUI (--gui, headless),
# which must have drawn frames and written its last one. With fast-discovery-server, four UAVs on
# six test hosts with the discovery_client profile (one Discovery Server on the ground station)
# must all reach too: static_peers discovery does not scale past four (docs/performance.md).
# Ends with one JSON line per mode. Needs root for the test hosts;
# without it only --local runs.
#   fleet_experiment_check.sh FLEET_EXPERIMENT
set -uo pipefail
fleet="$1"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
source "$(dirname "$0")/../../launch_scripts/lib/test_hosts.sh"
modes=(--local)
test_hosts_can_create && modes=(hosts --local)
test_hosts_can_create && command -v fast-discovery-server > /dev/null && modes+=(discovery_server)
fail=0
for mode in "${modes[@]}"; do
  out="$dir/${mode#--}"
  extra=(--uavs 2)
  [ "$mode" = --local ] && extra+=(--local --gui)
  [ "$mode" = discovery_server ] && extra=(--uavs 4 --profile discovery_client)
  timeout 240 "$fleet" "${extra[@]}" --out "$out" > "$out.json" 2> "$out.err"
  rc=$?
  python3 - "$rc" "$out" "$mode" <<'PY' || fail=1
import json, sys
rc, out, mode = int(sys.argv[1]), sys.argv[2], sys.argv[3]
n = 4 if mode == "discovery_server" else 2
try:
    r = json.loads(open(out + ".json").read().strip().splitlines()[-1])
except (OSError, ValueError, IndexError):
    print(json.dumps({"mode": mode, "rc": rc, "error": "no JSON line"}))
    sys.exit(1)
import os
gui_ok = mode != "--local" or (os.path.getsize(out + "/gui_last.png") > 0 if os.path.exists(out + "/gui_last.png") else False)
writers = {}
for k in range(1, n + 1):
    for node in ("setpoint_selector", "mission_monitor"):
        try:
            s = json.load(open("%s/uav%d/stats/%s.json" % (out, k, node)))
            writers["uav%d/%s" % (k, node)] = s["received"]["/uav/state"]["writers"]
        except (OSError, ValueError, KeyError):
            writers["uav%d/%s" % (k, node)] = None
per = r.get("per_uav", [])
print(json.dumps({"mode": mode, "rc": rc, "uavs": r.get("uavs"), "reached": r.get("reached"),
                  "collisions": r.get("collisions"), "per_uav_reached": [p.get("reached") for p in per],
                  "state_writers": writers, "gui_snapshot": gui_ok, "load": r.get("load")}))
ok = (rc == 0 and r.get("uavs") == n and r.get("trials") == n and r.get("reached") == n and r.get("collisions") == 0
      and len(per) == n and all(p.get("reached") == 1 and p.get("collisions") == 0 for p in per)
      and r.get("reached") == sum(p.get("reached", 0) for p in per)
      and all(v == 1 for v in writers.values()) and gui_ok)
sys.exit(0 if ok else 1)
PY
done
exit "$fail"
