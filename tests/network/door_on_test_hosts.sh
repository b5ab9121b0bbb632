#!/usr/bin/env bash
# The door experiment on three test hosts (run_scenario.sh --test-hosts: the ground station,
# the operator station and the drone link each a network namespace, joined by a bridge, no
# default route, the static_peers profile), with a 3 s link outage of the drone link host
# 4 s into the mission (its carrier lost). The trial must still reach its target without
# contact; the ground station's setpoint selector must report the state lost (one STATE_LOST
# warning) within 0.1 s of the outage's start (its state_timeout, 0.07 s, plus at most one 50 Hz
# tick and the warning's way), and restored within
# 0.5 s of the link's return. Measured from the warnings' stamps (every host shares the clock).
# Ends with one JSON line. Needs root; exit 77 (skipped) without.
#   door_on_test_hosts.sh RUN_SCENARIO BILATERAL_TOPIC
set -uo pipefail
run_scenario="$1" topic="$2"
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
"$run_scenario" --test-hosts --link-outage drone_link:4:3 --no-record --out "$dir/run" > "$dir/run.out" 2> "$dir/run.err" &
run=$!
pids+=("$run")
for _ in $(seq 200); do [ -s "$dir/run/test_hosts.txt" ] && break; kill -0 "$run" 2>/dev/null || break; sleep 0.05; done
ground=$(awk '$1 == "ground_station" {print $2}' "$dir/run/test_hosts.txt" 2>/dev/null)
[ -n "$ground" ] || { echo "run_scenario made no test hosts:"; cat "$dir/run.err"; exit 1; }
ip netns exec "$ground" "$topic" echo /uav/warning --json --timeout 90 --profile static_peers \
  --profiles-file "$dir/run/test_hosts_profiles.xml" > "$dir/warnings" 2> "$dir/echo.err" &
pids+=($!)
rc=124
for _ in $(seq 1200); do kill -0 "$run" 2>/dev/null || { wait "$run"; rc=$?; break; }; sleep 0.1; done
[ "$rc" = 124 ] && echo "run_scenario did not end within 120 s"
python3 - "$rc" "$dir/run.out" "$dir/run/link_outage.json" "$dir/warnings" <<'PY'
import json, sys
rc = int(sys.argv[1])
def last_json(path):
    try:
        return json.loads(open(path).read().strip().splitlines()[-1])
    except Exception:
        return {}
result, outage = last_json(sys.argv[2]), last_json(sys.argv[3])
lost, back = [], []
for line in open(sys.argv[4]):
    try:
        w = json.loads(line)
    except ValueError:
        continue
    if w.get("code") == 4 and w.get("source") == "setpoint_selector":
        t = w["header"]["stamp"]["sec"] + 1e-9 * w["header"]["stamp"]["nanosec"]
        (lost if w.get("active") else back).append(t)
down, up = outage.get("down_at", float("inf")), outage.get("up_at", float("inf"))
detect = min(lost) - down if lost else float("inf")
resume = min([t for t in back if t >= up], default=float("inf")) - up
out = {"rc": rc, "reached": result.get("reached"), "collisions": result.get("collisions"),
       "outage_s": round(up - down, 3) if lost else None, "state_lost_warnings": len(lost),
       "state_lost_after_s": round(detect, 3), "state_back_after_s": round(resume, 3)}
print(json.dumps(out))
ok = (rc == 0 and result.get("reached") == 1 and result.get("collisions") == 0 and len(lost) == 1
      and 0 <= detect <= 0.1 and 0 <= resume <= 0.5)
sys.exit(0 if ok else 1)
PY
