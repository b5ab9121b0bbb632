#!/usr/bin/env bash
# The door experiment on three test hosts (run_scenario.sh --test-hosts, the static_peers
# profile across the bridge) with two of the UAV's processes killed and restarted mid-flight
# (run_scenario.sh --restart, by PID, the same command on the same host): the planner
# (path_generator) 2 s into the mission and the executor (setpoint_selector) 5 s into it. Each
# second life must rejoin from the latched topics alone: the planner from the operator's target
# and r_s (it plans again and publishes a path), the executor from the planner's path and r_s
# (it publishes setpoints again from the drone link's state across the bridge); the trial must
# still reach its target without contact. Judged on the exit statistics of the restarted
# processes (samples received and written per topic) and the run's JSON line; ends with one
# JSON line. Needs root; exit 77 (skipped) without.
#   restart_on_test_hosts.sh RUN_SCENARIO
set -uo pipefail
run_scenario="$1"
source "$(dirname "$0")/../../launch_scripts/lib/test_hosts.sh"
test_hosts_require_root
dir="$(mktemp -d)"
run=""
cleanup() {
  [ -n "$run" ] && kill -TERM "$run" 2>/dev/null && wait "$run" 2>/dev/null
  rm -rf "$dir"
}
trap cleanup EXIT
timeout 150 "$run_scenario" --test-hosts --restart path_generator:2 --restart setpoint_selector:5 --no-record \
  --out "$dir/run" > "$dir/run.out" 2> "$dir/run.err" &
run=$!
wait "$run"
rc=$?
run=""
python3 - "$rc" "$dir/run" "$dir/run.out" <<'PY'
import json, os, sys
rc, run = int(sys.argv[1]), sys.argv[2]
def last_json(path):
    try:
        return json.loads(open(path).read().strip().splitlines()[-1])
    except Exception:
        return {}
def stats(name):
    try:
        return json.load(open(os.path.join(run, "stats", name + ".json")))
    except (OSError, ValueError):
        return {}
def count(s, way, topic):
    return s.get(way, {}).get(topic, {}).get("samples", 0)
result = last_json(sys.argv[3])
restarts = []
try:
    restarts = [json.loads(l) for l in open(os.path.join(run, "restarts.json")) if l.strip()]
except (OSError, ValueError):
    pass
planner, executor = stats("path_generator.restarted"), stats("setpoint_selector.restarted")
out = {"rc": rc, "reached": result.get("reached"), "collisions": result.get("collisions"),
       "restarted": [r.get("name") for r in restarts],
       "planner": {"target_in": count(planner, "received", "/uav/target"),
                   "safety_distance_in": count(planner, "received", "/uav/safety_distance"),
                   "path_out": count(planner, "written", "/uav/path")},
       "executor": {"path_in": count(executor, "received", "/uav/path"),
                    "safety_distance_in": count(executor, "received", "/uav/safety_distance"),
                    "state_in": count(executor, "received", "/uav/state"),
                    "setpoint_out": count(executor, "written", "/uav/setpoint")}}
print(json.dumps(out))
p, e = out["planner"], out["executor"]
ok = (rc == 0 and result.get("reached") == 1 and result.get("collisions") == 0
      and sorted(out["restarted"]) == ["path_generator", "setpoint_selector"]
      and p["target_in"] >= 1 and p["safety_distance_in"] >= 1 and p["path_out"] >= 1
      and e["path_in"] >= 1 and e["safety_distance_in"] >= 1 and e["state_in"] >= 100 and e["setpoint_out"] >= 50)
sys.exit(0 if ok else 1)
PY
