#!/usr/bin/env bash
# Two UAVs on four test hosts (launch_scripts/fleet_experiment.sh --uavs 2), UAV 1's drone link
# host losing its carrier for 3 s, 4 s into its mission. UAV 1 must report the state lost (one
# STATE_LOST warning of its setpoint selector) within 0.1 s of the outage's start (state_timeout
# 0.07 s, at most one 50 Hz tick, the warning's way), restored within 0.5 s of the link's return, and still reach its target without
# contact; UAV 2, whose link stays up, must not see a single STATE_LOST and must reach its target
# without contact too. Measured from the warnings' stamps, read on the ground station's test
# host under each UAV's namespace (every host shares the clock). Ends with one JSON line. Needs
# root; exit 77 (skipped) without.
#   fleet_link_outage.sh FLEET_EXPERIMENT BILATERAL_TOPIC
set -uo pipefail
fleet="$1" topic="$2"
source "$(dirname "$0")/../../launch_scripts/lib/test_hosts.sh"
test_hosts_require_root
dir="$(mktemp -d)"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null; done
  rm -rf "$dir"
}
trap cleanup EXIT
out="$dir/fleet"
"$fleet" --uavs 2 --link-outage uav1:4:3 --out "$out" > "$dir/fleet.json" 2> "$dir/fleet.err" &
run=$!
pids+=("$run")
# The ground station's test host, once the script has made the hosts.
ground=""
for _ in $(seq 600); do
  ground=$(awk '$1 == "ground_station" {print $2}' "$out/hosts_uav2.txt" 2>/dev/null)
  [ -n "$ground" ] && break
  kill -0 "$run" 2>/dev/null || break
  sleep 0.05
done
[ -n "$ground" ] || { echo "fleet_experiment made no test hosts:"; cat "$dir/fleet.err"; exit 1; }
for k in 1 2; do
  ip netns exec "$ground" "$topic" echo /uav/warning --ns "/uav$k" --json --timeout 150 --profile static_peers \
    --profiles-file "$out/test_hosts_profiles.xml" > "$dir/warnings$k" 2> "$dir/echo$k.err" &
  pids+=($!)
done
rc=124
for _ in $(seq 1800); do kill -0 "$run" 2>/dev/null || { wait "$run"; rc=$?; break; }; sleep 0.1; done
[ "$rc" = 124 ] && echo "fleet_experiment did not end within 180 s"
python3 - "$rc" "$dir/fleet.json" "$out/link_outage.json" "$dir/warnings1" "$dir/warnings2" <<'PY'
import json, sys
rc = int(sys.argv[1])
def last_json(path):
    try:
        return json.loads(open(path).read().strip().splitlines()[-1])
    except Exception:
        return {}
fleet, outage = last_json(sys.argv[2]), last_json(sys.argv[3])
def state_lost(path):  # (stamps of STATE_LOST raised, stamps of it cleared) by the setpoint selector
    lost, back = [], []
    for line in open(path):
        try:
            w = json.loads(line)
        except ValueError:
            continue
        if w.get("code") == 4 and w.get("source") == "setpoint_selector":
            t = w["header"]["stamp"]["sec"] + 1e-9 * w["header"]["stamp"]["nanosec"]
            (lost if w.get("active") else back).append(t)
    return lost, back
lost1, back1 = state_lost(sys.argv[4])
lost2, _ = state_lost(sys.argv[5])
down, up = outage.get("down_at", float("inf")), outage.get("up_at", float("inf"))
detect = min(lost1) - down if lost1 else float("inf")
resume = min([t for t in back1 if t >= up], default=float("inf")) - up
per = fleet.get("per_uav", [{}, {}])
out = {"rc": rc, "outage_uav": outage.get("uav"), "outage_s": round(up - down, 3) if outage else None,
       "per_uav_reached": [p.get("reached") for p in per], "collisions": fleet.get("collisions"),
       "uav1_state_lost_warnings": len(lost1), "uav1_state_lost_after_s": round(detect, 3),
       "uav1_state_back_after_s": round(resume, 3), "uav2_state_lost_warnings": len(lost2)}
print(json.dumps(out))
ok = (rc == 0 and outage.get("uav") == 1 and fleet.get("uavs") == 2 and fleet.get("collisions") == 0
      and len(per) == 2 and all(p.get("reached") == 1 and p.get("collisions") == 0 for p in per)
      and len(lost1) == 1 and 0 <= detect <= 0.1 and 0 <= resume <= 0.5 and len(lost2) == 0)
sys.exit(0 if ok else 1)
PY
