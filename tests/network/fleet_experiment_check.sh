#!/usr/bin/env bash
# launch_scripts/fleet_experiment.sh (its default: one simulated supervisor for the fleet; the
# secured run has one operator per UAV) with two UAVs, on four test hosts and then on loopback
# (--local): every UAV reaches its target without contact, the fleet's JSON totals its UAVs'
# lines, and the namespaces keep the UAVs apart on the one DDS domain: each UAV's setpoint
# selector and mission monitor read /uav/state from exactly one writer, its own uav_sim (two,
# if the namespaces leaked). The loopback run also starts the fleet's one GUI (--gui, headless),
# which must have drawn frames and written its last one. With fast-discovery-server, four UAVs on
# six test hosts with the discovery_client profile (one Discovery Server on the ground station)
# must all reach too: static_peers discovery does not scale past four (docs/performance.md).
# Then, on loopback, two UAVs with one simulated supervisor (--one-operator): both reach, and the
# supervisor serves one UAV at a time: its gestures into each UAV's namespace (echoed here) never
# overlap: no fist session (fist .. rest) of one UAV overlaps one of the other, and no target is
# selected for one while a fist session of the other runs.
# And two UAVs secured (--secure: one keystore per UAV namespace): both reach; while they fly, an
# unauthenticated reader of /uav1/uav/state gets nothing, UAV 1's own gui identity gets the state.
# And secured with the one supervisor and the fleet GUI (--secure --one-operator --gui: the UAVs'
# keystores share the fleet's CA, the supervisor and the GUI run as the fleet's own identities):
# both reach, the supervisor served both (four services), the GUI drew its last frame.
# And two UAVs sharing one room on loopback (--shared-room, seed 2: the plan that ends in contact
# in the door when the UAVs do not keep apart, monte_carlo --uavs 2 --seed 2 --trials 1 --param
# path_generator.keep_apart=false --param setpoint_selector.keep_apart=false), twice: with the
# one simulated supervisor giving each UAV its own scenario's targets (--one-operator: it served
# both, four services), and secured (--secure: the UAVs' keystores share one CA); each time both
# reach, no contact between them, each UAV's planner heard both UAVs on the one /fleet/position
# topic (two writers across the namespaces; mutation checked: keystores with a CA each, as for
# separate rooms, leave each planner one writer, its own), and they came within 1 m of each other.
# And two UAVs on loopback with the one supervisor wearing one emulated suit and Myo for the fleet
# (--devices): xsens_driver, myo_driver and the fleet's operator station (supervision_router)
# between them and the UAVs; both reach, the supervisor double-tapped the station over to the UAV
# it served (station switches and taps at least one each), the devices' hand and gestures reached
# the UAVs through the station, and the gestures it gave each namespace (echoed here) never
# overlap in fist sessions. Mutation checked: a station that ignores the double tap (every
# gesture to UAV 1) fails it: the supervisor, serving UAV 2 first, taps for it to no end and
# neither UAV reaches. Then the same secured (devices_secure: --devices --secure, the station's
# processes as the fleet's own identities): both reach through the station (mutation checked:
# the station's identity without its relays' grants in the namespaces: the station cannot start
# and neither UAV reaches).
# Ends with one JSON line per mode. Needs root for the test hosts;
# without it only --local runs. FLEET_CHECK_MODES (below) picks modes.
#   fleet_experiment_check.sh FLEET_EXPERIMENT BILATERAL_TOPIC
set -uo pipefail
fleet="$1" topic="$2"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
source "$(dirname "$0")/../../launch_scripts/lib/test_hosts.sh"
modes=(--local one_operator devices devices_secure secure secure_one_operator shared_room shared_room_secure)
test_hosts_can_create && modes=(hosts --local one_operator devices devices_secure secure secure_one_operator shared_room
  shared_room_secure)
test_hosts_can_create && command -v fast-discovery-server > /dev/null && modes+=(discovery_server)
# FLEET_CHECK_MODES="devices one_operator": only those modes (a developer's quick run).
[ -n "${FLEET_CHECK_MODES:-}" ] && read -ra modes <<< "$FLEET_CHECK_MODES"
fail=0
for mode in "${modes[@]}"; do
  out="$dir/${mode#--}"
  extra=(--uavs 2)
  [ "$mode" = --local ] && extra+=(--local --gui)
  [ "$mode" = discovery_server ] && extra=(--uavs 4 --profile discovery_client)
  [ "$mode" = secure_one_operator ] && extra+=(--local --secure "$dir/keys_fleet" --one-operator --gui)
  [ "$mode" = shared_room ] && extra+=(--local --shared-room --seed 2 --one-operator)
  [ "$mode" = shared_room_secure ] && extra+=(--local --shared-room --seed 2 --secure "$dir/keys_shared")
  echoes=()
  [ "$mode" = devices ] && extra+=(--local --devices)
  [ "$mode" = devices_secure ] && extra+=(--local --devices --secure "$dir/keys_station")
  if [ "$mode" = one_operator ] || [ "$mode" = devices ] || [ "$mode" = devices_secure ]; then
    [ "$mode" = one_operator ] && extra+=(--local --one-operator)
    for k in 1 2; do
      if [ "$mode" = devices_secure ]; then  # as UAV K's parameter handler, once its keystore exists
        (
          for _ in $(seq 200); do [ -f "$dir/keys_station/uav$k/enclaves/parameter_handler/permissions.p7s" ] && break; sleep 0.1; done
          exec "$topic" echo /operator/gesture --ns "/uav$k" --json --timeout 200 \
            --secure "$dir/keys_station/uav$k" --identity parameter_handler
        ) > "$out.gestures$k" 2> /dev/null &
      else
        "$topic" echo /operator/gesture --ns "/uav$k" --json --timeout 200 > "$out.gestures$k" 2> /dev/null &
      fi
      echoes+=($!)
    done
  fi
  if [ "$mode" = secure ]; then
    extra+=(--local --secure "$dir/keys")
    ( # once the keystores exist: a stranger and UAV 1's own GUI identity read UAV 1's state
      for _ in $(seq 200); do [ -d "$dir/keys/uav2/enclaves" ] && break; sleep 0.1; done
      "$topic" echo /uav/state --ns /uav1 --count 1 --timeout 15 > /dev/null 2>&1; echo "$?" > "$out.stranger"
    ) &
    echoes+=($!)
    (
      for _ in $(seq 200); do [ -d "$dir/keys/uav2/enclaves" ] && break; sleep 0.1; done
      "$topic" echo /uav/state --ns /uav1 --secure "$dir/keys/uav1" --identity gui --count 1 --timeout 15 > /dev/null 2>&1
      echo "$?" > "$out.own"
    ) &
    echoes+=($!)
  fi
  timeout 240 "$fleet" "${extra[@]}" --out "$out" > "$out.json" 2> "$out.err"
  rc=$?
  if [ "$mode" = secure ]; then
    for p in "${echoes[@]}"; do wait "$p" 2>/dev/null; done  # both end within their 15 s
  else
    for p in "${echoes[@]}"; do kill -TERM "$p" 2>/dev/null; wait "$p" 2>/dev/null; done
  fi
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
gui_ok = mode not in ("--local", "secure_one_operator") or (
    os.path.getsize(out + "/gui_last.png") > 0 if os.path.exists(out + "/gui_last.png") else False)
def gestures(k):  # (stamp, gesture) of the operator's events into UAV k's namespace
    events = []
    try:
        for line in open("%s.gestures%d" % (out, k)):
            try:
                g = json.loads(line)
            except ValueError:
                continue
            events.append((g["header"]["stamp"]["sec"] + 1e-9 * g["header"]["stamp"]["nanosec"], g["gesture"]))
    except OSError:
        pass
    return events
def fist_sessions(events):  # [start, end] from each fist to the next rest
    sessions, start = [], None
    for t, g in events:
        if g == 1 and start is None:
            start = t
        elif g == 0 and start is not None:
            sessions.append((start, t))
            start = None
    if start is not None:
        sessions.append((start, float("inf")))
    return sessions
one_at_a_time = None
secured = None
if mode == "secure":
    def rc_of(name):
        try:
            return int(open(out + "." + name).read())
        except (OSError, ValueError):
            return None
    secured = {"stranger_echo_rc": rc_of("stranger"), "own_identity_echo_rc": rc_of("own")}
if mode in ("one_operator", "devices", "devices_secure"):
    e1, e2 = gestures(1), gestures(2)
    s1, s2 = fist_sessions(e1), fist_sessions(e2)
    overlap = any(a < d and c < b for a, b in s1 for c, d in s2)
    spread_inside = any(g == 4 and any(a < t < b for a, b in other) for ev, other in ((e1, s2), (e2, s1))
                        for t, g in ev)
    one_at_a_time = {"fist_sessions": [len(s1), len(s2)], "overlap": overlap, "selection_during_other": spread_inside}
writers = {}
for k in range(1, n + 1):
    for node in ("setpoint_selector", "mission_monitor"):
        try:
            s = json.load(open("%s/uav%d/stats/%s.json" % (out, k, node)))
            writers["uav%d/%s" % (k, node)] = s["received"]["/uav/state"]["writers"]
        except (OSError, ValueError, KeyError):
            writers["uav%d/%s" % (k, node)] = None
per = r.get("per_uav", [])
shared = None
if mode.startswith("shared_room"):
    heard = {}
    for k in range(1, n + 1):
        try:
            s = json.load(open("%s/uav%d/stats/path_generator.json" % (out, k)))
            heard["uav%d" % k] = s["received"]["/fleet/position"]["writers"]
        except (OSError, ValueError, KeyError):
            heard["uav%d" % k] = None
    shared = {"uav_contacts": r.get("uav_contacts"), "min_separation_m": r.get("min_separation_m"),
              "fleet_position_writers": heard}
print(json.dumps({"mode": mode, "shared_room": shared, "rc": rc, "uavs": r.get("uavs"), "reached": r.get("reached"),
                  "collisions": r.get("collisions"), "per_uav_reached": [p.get("reached") for p in per],
                  "state_writers": writers, "gui_snapshot": gui_ok, "one_at_a_time": one_at_a_time, "secured": secured,
                  "operator": r.get("operator"), "station": r.get("station"), "load": r.get("load")}))
ok = (rc == 0 and r.get("uavs") == n and r.get("trials") == n and r.get("reached") == n and r.get("collisions") == 0
      and len(per) == n and all(p.get("reached") == 1 and p.get("collisions") == 0 for p in per)
      and r.get("reached") == sum(p.get("reached", 0) for p in per)
      and all(v == 1 for v in writers.values()) and gui_ok)
if mode == "secure":
    ok = ok and secured["stranger_echo_rc"] not in (0, None) and secured["own_identity_echo_rc"] == 0
if mode.startswith("shared_room"):
    sep = shared["min_separation_m"]
    ok = (ok and r.get("shared_room") is True and shared["uav_contacts"] == 0 and isinstance(sep, (int, float))
          and 0 < sep < 1.0 and all(v == 2 for v in shared["fleet_position_writers"].values()))
if mode in ("shared_room", "secure_one_operator"):
    op = r.get("operator") or {}
    ok = ok and r.get("operator_per_uav") is False and (op.get("services") or 0) >= 4
if mode in ("devices", "devices_secure"):
    op, st = r.get("operator") or {}, r.get("station") or {}
    ok = (ok and (op.get("station_taps") or 0) >= 1 and (st.get("switches") or 0) >= 1
          and (st.get("gestures_routed") or 0) >= 4 and (st.get("hands_routed") or 0) > 0
          and (st.get("myo_routed") or 0) > 0)
if mode in ("one_operator", "devices", "devices_secure"):
    op = r.get("operator") or {}
    ok = (ok and r.get("operator_per_uav") is False and (op.get("services") or 0) >= 4
          and min(one_at_a_time["fist_sessions"]) >= 1 and not one_at_a_time["overlap"]
          and not one_at_a_time["selection_during_other"])
sys.exit(0 if ok else 1)
PY
done
exit "$fail"
