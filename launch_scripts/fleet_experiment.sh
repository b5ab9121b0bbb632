#!/usr/bin/env bash
# Several UAVs at once, each its own door crossing: one run_scenario.sh per UAV, every one of its
# processes under the ROS namespace /uavK (so the runs share one DDS domain without seeing each
# other's samples), on test hosts: network namespaces this script creates and deletes (the
# ground station 10.77.0.1, the operator station 10.77.0.2, UAV K's drone link 10.77.0.(K+2)),
# joined by veth pairs and a bridge, no default route, the static_peers profile listing every
# address; or all on this machine's loopback with --local. Ends with one JSON line: the keys of
# run_scenario.sh totalled over the fleet (trials, reached, collisions, help_requests, ...; the
# least min_clearance_m and min_gap_m; as_expected counted), "uavs":N, "per_uav":[{...}, ...] with
# each UAV's own line, and "load": the wall time, each station's CPU time per second of it (the
# sum over its processes, from their exit statistics), on test hosts each link's traffic, and
# first_target_s: per UAV the seconds from its operator's first cycle to its first /uav/target
# (the start delay, the selection, and the time discovery kept the operator's events from
# their readers).
# Exit 0 exactly when every UAV's run ended as expected without contact.
#
# The operator: one simulated supervisor serves the whole fleet (operator_sim --fleet on the
# operator station): it sets every UAV's targets and answers their help requests one UAV at a
# time, the others waiting in turn (each UAV keeps its parameter handler, task manager and
# feedback generator in its namespace); with --operator-per-uav each UAV has its own simulated
# operator in its namespace instead (what --secure runs). Without --shared-room the UAVs fly
# separate copies of the room and do not see each other; with it they share one room (each its
# own start and target, fleet_scenarios), each planner keeping apart from the others and each
# referee measuring the separation (uav_contacts, min_separation_m). One GUI shows them all (--gui).
# Discovery: static_peers (default) carries four UAVs on a 2-core host; --profile
# discovery_client (a Discovery Server on the ground station) eight (docs/performance.md, scale).
#
# usage: launch_scripts/fleet_experiment.sh --uavs N [options]
#   --uavs N             how many UAVs (1-16)
#   --local              every process on this machine's loopback (no root needed)
#   --environment NAME   the scenario every UAV flies (default door)
#   --trials N           trials per UAV (default 1)
#   --seed N             UAV K flies seed N + K - 1 (default 1)
#   --out DIR            output folder (default runs/fleet-<date>); UAV K's run in DIR/uavK
#   --shared-room        the UAVs share one room: UAV K starts and flies where fleet trial 1 of
#                        `monte_carlo --uavs N --seed S` puts it (DIR/scenarios/uavK.yaml, written by
#                        fleet_scenarios), the same crossing direction for all, each an obstacle of
#                        the others' planners (/fleet/position); an operator per UAV unless
#                        --one-operator is given (then the one supervisor gives each UAV the
#                        targets of its own scenario, one UAV at a time); one trial; with
#                        --secure the UAVs' keystores share one CA (DIR/ca), so that they
#                        authenticate each other on the fleet topic
#   --record             record each UAV's topics into DIR/uavK/recording.mcap
#   --profile NAME       on test hosts: static_peers (default: every host's address listed) or
#                        discovery_client (a Fast DDS Discovery Server on the ground station,
#                        10.77.0.1:11811, run as a backup server by this script; needs
#                        fast-discovery-server)
#   --secure DIR         DDS Security, one keystore per UAV (DIR/uavK, made with launch_scripts/
#                        keystore.sh init DIR/uavK --ns /uavK where missing): each UAV's processes
#                        authenticated, each allowed only its own namespace's topics (and the
#                        fleet's); the UAVs' CAs differ, so no UAV's identity is accepted by
#                        another; an operator per UAV unless --one-operator is given; with
#                        --shared-room, --one-operator or --gui one CA for the fleet (DIR/ca) and
#                        the fleet's own identities for the supervisor and the GUI (DIR/fleet:
#                        keystore.sh init DIR/fleet --fleet /uav1,... --ca DIR/ca)
#   --one-operator       one simulated supervisor for the fleet, serving one UAV at a time (default,
#                        except with --shared-room or --secure)
#   --operator-per-uav   each UAV its own simulated operator
#   --devices            the one supervisor wears one emulated suit and Myo for the whole fleet
#                        (operator_sim --fleet --devices), read by xsens_driver and myo_driver on
#                        the operator station and given to the supervised UAV by the fleet's
#                        operator station (supervision_router): the supervisor double-taps until
#                        the station supervises the UAV it serves; at most 8 UAVs; not with
#                        --operator-per-uav; with --secure the station's processes run as the
#                        fleet's own identities (DIR/fleet); the JSON line adds "station"
#   --gui                one GUI for the whole fleet on the operator station (gui --fleet): every
#                        UAV in one map, keys 1-9 select the one supervised; a window with a
#                        display, else headless frames in DIR/gui/ and DIR/gui_last.png
#   --link-outage uavK:AT:DURATION  on test hosts: UAV K's drone link host loses its carrier AT
#                        seconds after that UAV's mission starts, for DURATION seconds (the
#                        other UAVs' links stay up); the times in DIR/link_outage.json
#   -h, --help
set -uo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
uavs="" local_run=0 env_name=door trials=1 seed=1 out="" record=0 outage="" gui=0 profile=static_peers one_operator="" secure=""
shared_room=0 devices=0
usage() { awk 'NR > 1 && /^#/ {sub(/^# ?/, ""); print; next} NR > 1 {exit}' "$0"; }  # the header above
die() { echo "fleet_experiment: $*" >&2; exit 2; }
while [ $# -gt 0 ]; do
  case "$1" in
    --uavs) uavs="${2:?--uavs needs a number}"; shift ;;
    --local) local_run=1 ;;
    --environment) env_name="${2:?}"; shift ;;
    --trials) trials="${2:?}"; shift ;;
    --seed) seed="${2:?}"; shift ;;
    --out) out="${2:?}"; shift ;;
    --record) record=1 ;;
    --shared-room) shared_room=1 ;;
    --gui) gui=1 ;;
    --devices) devices=1 ;;
    --one-operator) one_operator=1 ;;
    --operator-per-uav) one_operator=0 ;;
    --secure) secure="${2:?--secure needs a keystore folder}"; shift ;;
    --profile) profile="${2:?--profile needs static_peers or discovery_client}"; shift ;;
    --link-outage) outage="${2:?--link-outage needs uavK:AT:DURATION}"; shift ;;
    -h|--help) usage; exit 0 ;;
    *) die "unknown option '$1' (see --help)" ;;
  esac
  shift
done
[[ "$uavs" =~ ^[1-9][0-9]*$ ]] && [ "$uavs" -le 16 ] || die "--uavs needs a number from 1 to 16"
[[ "$trials" =~ ^[1-9][0-9]*$ ]] || die "--trials needs a positive integer"
[[ "$seed" =~ ^[0-9]+$ ]] || die "--seed needs a non-negative integer"
case "$profile" in
  static_peers) ;;
  discovery_client)
    [ "$local_run" = 0 ] || die "--profile discovery_client runs on test hosts (not --local)"
    server_bin="$(command -v fast-discovery-server)" || die "--profile discovery_client needs fast-discovery-server (fastdds-tools)"
    ;;
  *) die "--profile must be static_peers or discovery_client" ;;
esac
if [ "$devices" = 1 ]; then
  [ "$one_operator" != 0 ] || die "--devices: one supervisor wears the suit and Myo (not with --operator-per-uav)"
  one_operator=1
  [ "$uavs" -le 8 ] || die "--devices: the armband taps a UAV's number up to 8 (--uavs 1-8)"
fi
if [ "$shared_room" = 1 ]; then
  [ "$uavs" -ge 2 ] || die "--shared-room needs at least 2 UAVs"
  [ "$trials" = 1 ] || die "--shared-room flies one trial"
  [ -n "$one_operator" ] || one_operator=0  # an operator per UAV unless --one-operator is given
fi
if [ -n "$secure" ]; then
  [ -n "$one_operator" ] || one_operator=0  # secured: an operator per UAV unless --one-operator
  mkdir -p "$secure" || die "cannot create $secure"
  secure="$(cd "$secure" && pwd)"
  # Separate rooms, each UAV its own operator: a CA per UAV (no UAV's identity is accepted by
  # another). A shared room, the one supervisor or the fleet GUI: one CA for the fleet
  # ($secure/ca), so that the UAVs authenticate each other on /fleet/position and the fleet's
  # own identities ($secure/fleet: operator_sim, gui) are accepted by every UAV; each UAV's
  # permissions still name only its own namespace's topics and the fleet's.
  fleet_ca=0
  { [ "$shared_room" = 1 ] || [ "$one_operator" = 1 ] || [ "$gui" = 1 ]; } && fleet_ca=1
  ca_args=()
  [ "$fleet_ca" = 1 ] && ca_args=(--ca "$secure/ca")
  for k in $(seq "$uavs"); do
    if [ -d "$secure/uav$k/enclaves" ]; then
      if [ "$fleet_ca" = 1 ]; then
        cmp -s "$secure/uav$k/public/ca.cert.pem" "$secure/ca/public/ca.cert.pem" ||
          die "--secure: $secure/uav$k has a CA of its own (made for UAVs that share no CA); give a new folder"
      else
        [ ! -f "$secure/uav$k/private/ca_dir" ] ||
          die "--secure: $secure/uav$k shares the fleet's CA (made for a shared room, one supervisor or the GUI); give a new folder"
      fi
      continue
    fi
    "$root/launch_scripts/keystore.sh" init "$secure/uav$k" --ns "/uav$k" "${ca_args[@]}" > /dev/null ||
      die "cannot make the keystore $secure/uav$k"
  done
  if [ "$fleet_ca" = 1 ]; then
    if [ -d "$secure/fleet/enclaves" ]; then
      grep -q "rt/uav$uavs/" "$secure/fleet/enclaves/operator_sim/.subscribe" ||
        die "--secure: $secure/fleet was made for fewer than $uavs UAVs; give a new folder"
      [ -d "$secure/fleet/enclaves/supervision_router" ] ||
        die "--secure: $secure/fleet has no operator station identities (made by an older keystore.sh); give a new folder"
    else
      "$root/launch_scripts/keystore.sh" init "$secure/fleet" --fleet "$(seq -s, -f "/uav%g" "$uavs")" \
        --ca "$secure/ca" > /dev/null || die "cannot make the fleet's keystore $secure/fleet"
    fi
  fi
fi
outage_uav="" outage_at="" outage_for=""
if [ -n "$outage" ]; then
  [ "$local_run" = 0 ] || die "--link-outage needs test hosts (not --local)"
  IFS=: read -r outage_uav outage_at outage_for <<< "$outage"
  [[ "$outage_uav" =~ ^uav([1-9][0-9]*)$ ]] && [ "${BASH_REMATCH[1]}" -le "$uavs" ] ||
    die "--link-outage $outage: the host must be uav1 to uav$uavs"
  outage_uav="${BASH_REMATCH[1]}"
  [[ "$outage_at" =~ ^[0-9]+([.][0-9]+)?$ && "$outage_for" =~ ^[0-9]+([.][0-9]+)?$ ]] ||
    die "--link-outage $outage: AT and DURATION must be seconds"
fi
[ -n "$one_operator" ] || one_operator=1
bin="$root/install/bin"
[ -x "$bin/mission_monitor" ] || die "components not built: run launch_scripts/setup.sh first"
case "$env_name" in *.yaml) scenario_file="$env_name" ;; *) scenario_file="$root/config/scenarios/$env_name.yaml" ;; esac
fleet_ns=$(seq -s, -f "/uav%g" "$uavs")
operator_args=(--config "$root/config/components/operator_sim.yaml" --scenario "$scenario_file" --fleet "$fleet_ns"
  --trials "$trials" --seed "$seed" --operator attentive)
[ "${fleet_ca:-0}" = 1 ] && operator_args+=(--secure "$secure/fleet")
device_host=127.0.0.1
[ "$local_run" = 0 ] && device_host=10.77.0.2  # the operator station's address
[ "$devices" = 1 ] && operator_args+=(--devices --device-host "$device_host")
source "$root/launch_scripts/lib/test_hosts.sh"
if [ "$local_run" = 0 ]; then
  test_hosts_can_create || die "test hosts need root and iproute2 (network namespaces); or give --local"
fi
[ -n "$out" ] || out="$root/runs/fleet-$(date +%Y%m%d-%H%M%S)-$$"
mkdir -p "$out" || die "cannot create $out"
if [ "$shared_room" = 1 ]; then  # one room: each UAV its own start and target in it
  "$bin/fleet_scenarios" --scenario "$scenario_file" --uavs "$uavs" --seed "$seed" --out "$out/scenarios" \
    > "$out/scenarios.json" 2> "$out/scenarios.log" || die "cannot place the fleet: $(tail -1 "$out/scenarios.log")"
  # The one supervisor gives each UAV the targets of its own scenario.
  operator_args+=(--fleet-scenarios "$(seq -s, -f "$out/scenarios/uav%g.yaml" "$uavs")")
fi
if [ "$one_operator" = 1 ]; then  # checked before any process starts (each UAV's run checks its own)
  msg="$("$bin/operator_sim" --check "${operator_args[@]}" 2>&1 >/dev/null)" || die "the fleet's supervisor: ${msg:-invalid configuration}"
fi

runs=()
station_pids=()
cleanup() {
  trap - EXIT INT TERM
  local p
  for p in "${runs[@]}"; do kill -TERM "$p" 2>/dev/null; done
  for p in "${runs[@]}"; do wait "$p" 2>/dev/null; done
  [ -n "${outage_pid:-}" ] && kill "$outage_pid" 2>/dev/null && wait "$outage_pid" 2>/dev/null
  [ -n "${gui_pid:-}" ] && kill -TERM "$gui_pid" 2>/dev/null && wait "$gui_pid" 2>/dev/null
  [ -n "${operator_pid:-}" ] && kill -TERM "$operator_pid" 2>/dev/null && wait "$operator_pid" 2>/dev/null
  for p in "${station_pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
  for p in "${station_pids[@]}"; do wait "$p" 2>/dev/null; done
  [ -n "${server_pid:-}" ] && kill -TERM "$server_pid" 2>/dev/null && wait "$server_pid" 2>/dev/null
  if [ "$local_run" = 1 ]; then rm -rf "$test_hosts_dir"; else test_hosts_cleanup; fi
}
trap cleanup EXIT
trap 'echo "fleet_experiment: interrupted" >&2; exit 130' INT TERM

# A link's bytes (received + sent) as its host sees them.
link_bytes() {  # link_bytes K
  ip -n "${test_host[$1]}" -s -j link show dev "$(test_hosts_link "$1")" 2>/dev/null |
    python3 -c 'import json, sys; s = json.load(sys.stdin)[0]["stats64"]; print(s["rx"]["bytes"] + s["tx"]["bytes"])'
}
if [ "$local_run" = 0 ]; then
  test_hosts_create "$((uavs + 2))"
  test_hosts_profiles "$root/config/dds/profiles.xml" "$out/test_hosts_profiles.xml"
  declare -A bytes0
  for k in $(seq "$((uavs + 2))"); do bytes0[$k]=$(link_bytes "$k"); done
  if [ "$profile" = discovery_client ]; then
    # The server of the shipped profile (id 0) on the ground station, as a backup server (its
    # state in its own folder).
    mkdir -p "$out/discovery_server"
    (cd "$out/discovery_server" && exec ip netns exec "${test_host[1]}" "$server_bin" -i 0 -l 10.77.0.1 -p 11811 -b \
      > "$out/discovery_server.log" 2>&1) &
    server_pid=$!
  fi
fi
record_arg=--no-record
[ "$record" = 1 ] && record_arg=--record
t0=$(date +%s.%N)
for k in $(seq "$uavs"); do
  uav_env="$env_name"
  [ "$shared_room" = 1 ] && uav_env="$out/scenarios/uav$k.yaml"
  args=(--environment "$uav_env" --trials "$trials" --seed "$((seed + k - 1))" --ns "/uav$k" --out "$out/uav$k"
    "$record_arg")
  [ "$one_operator" = 1 ] && args+=(--operator human)  # no simulated operator of its own
  [ -n "$secure" ] && args+=(--secure "$secure/uav$k")
  if [ "$local_run" = 0 ]; then
    hosts="$out/hosts_uav$k.txt"
    printf 'ground_station %s 10.77.0.1\noperator_station %s 10.77.0.2\ndrone_link %s 10.77.0.%d\n' \
      "${test_host[1]}" "${test_host[2]}" "${test_host[$((k + 2))]}" "$((k + 2))" > "$hosts"
    args+=(--hosts-file "$hosts" --hosts-profiles "$out/test_hosts_profiles.xml" --profile "$profile")
  fi
  "$root/launch_scripts/run_scenario.sh" "${args[@]}" > "$out/uav$k.json" 2> "$out/uav$k.log" &
  runs+=("$!")
done
on_operator_station=()
dds_station_args=()
if [ "$local_run" = 0 ]; then
  on_operator_station=(ip netns exec "${test_host[2]}")
  dds_station_args=(--profile "$profile" --profiles-file "$out/test_hosts_profiles.xml")
fi
station_secure=()
[ "$devices" = 1 ] && [ "${fleet_ca:-0}" = 1 ] && station_secure=(--secure "$secure/fleet")
if [ "$devices" = 1 ]; then
  # The operator station's own processes: the suit's and the Myo's drivers (as for one UAV, no
  # namespace) and the station that gives them to the supervised UAV.
  "${on_operator_station[@]}" "$bin/xsens_driver" "${dds_station_args[@]}" "${station_secure[@]}" --bind "$device_host" --port 9763 \
    --stats "$out/xsens_driver_stats.json" > "$out/xsens_driver.log" 2>&1 &
  station_pids+=("$!")
  "${on_operator_station[@]}" "$bin/myo_driver" "${dds_station_args[@]}" "${station_secure[@]}" --host "$device_host" --port 5000 \
    --stats "$out/myo_driver_stats.json" > "$out/myo_driver.log" 2>&1 &
  station_pids+=("$!")
  "${on_operator_station[@]}" "$bin/supervision_router" "${dds_station_args[@]}" "${station_secure[@]}" --fleet "$fleet_ns" \
    --stats "$out/supervision_router_stats.json" > "$out/supervision_router.log" 2>&1 &
  station_pids+=("$!")
fi
operator_pid=""
if [ "$one_operator" = 1 ]; then
  "${on_operator_station[@]}" "$bin/operator_sim" "${dds_station_args[@]}" "${operator_args[@]}" \
    --stats "$out/operator_sim_stats.json" > "$out/operator_sim.log" 2>&1 &
  operator_pid=$!
fi
gui_pid=""
if [ "$gui" = 1 ]; then
  gui_args=(--scenario "$scenario_file" --config "$root/config/components/path_generator.yaml"
    --fleet "$fleet_ns" --snapshot "$out/gui_last.png")
  [ "${fleet_ca:-0}" = 1 ] && gui_args+=(--secure "$secure/fleet")
  if [ -z "${DISPLAY:-}" ] && [ -z "${QT_QPA_PLATFORM:-}" ]; then
    mkdir -p "$out/gui"
    gui_args+=(--headless --rate 5 --frames-dir "$out/gui")
  fi
  "${on_operator_station[@]}" "$bin/gui" "${dds_station_args[@]}" "${gui_args[@]}" > "$out/gui.log" 2>&1 &
  gui_pid=$!
fi
if [ -n "$outage_uav" ]; then
  # The fault: UAV K's drone link port on the bridge down, then up, timed from the start of its
  # mission (its mission_monitor opens DIR/uavK/result.json when it starts).
  (
    for _ in $(seq 1200); do [ -e "$out/uav$outage_uav/result.json" ] && break; sleep 0.05; done
    sleep "$outage_at"
    down=$(date +%s.%N); test_hosts_set_link "$((outage_uav + 2))" down
    sleep "$outage_for"
    up=$(date +%s.%N); test_hosts_set_link "$((outage_uav + 2))" up
    echo "{\"uav\":$outage_uav,\"down_at\":$down,\"up_at\":$up}" > "$out/link_outage.json"
  ) &
  outage_pid=$!
fi
echo "fleet_experiment: $uavs UAV(s) in $env_name, $trials trial(s) each, $([ "$local_run" = 1 ] && echo "on loopback" || echo "on $((uavs + 2)) test hosts"), output $out" >&2
rc=0
for k in $(seq "$uavs"); do
  wait "${runs[$((k - 1))]}" || rc=1
done
runs=()
if [ -n "$operator_pid" ]; then  # its exit statistics, after the runs it served
  kill -TERM "$operator_pid" 2>/dev/null
  wait "$operator_pid" 2>/dev/null
  operator_pid=""
fi
for p in "${station_pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
for p in "${station_pids[@]}"; do wait "$p" 2>/dev/null; done
station_pids=()
wall=$(python3 -c "import time; print(time.time() - $t0)")
links="{}"
if [ "$local_run" = 0 ]; then
  links="{"
  for k in $(seq "$((uavs + 2))"); do
    name=$([ "$k" = 1 ] && echo ground_station || { [ "$k" = 2 ] && echo operator_station || echo "uav$((k - 2))"; })
    b=$(link_bytes "$k")
    links+="$([ "$k" = 1 ] || echo ,)\"$name\":$(python3 -c "print(round(($b - ${bytes0[$k]}) / 1000 / $wall, 1))")"
  done
  links+="}"
fi
# Which machine each component runs on (the manifest), for the stations' CPU time.
"$bin/bilateral_launch_plan" --hosts 2>/dev/null | cut -f1,2 > "$out/machines.txt"
python3 - "$out" "$uavs" "$wall" "$links" "$one_operator" "$shared_room" "$devices" <<'PY'
import glob, json, os, sys
out, uavs, wall, links = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), json.loads(sys.argv[4])
one_operator, shared_room, devices = sys.argv[5] == "1", sys.argv[6] == "1", sys.argv[7] == "1"
machine = {"recorder": "ground_station", "mission_monitor": "ground_station"}
for line in open(os.path.join(out, "machines.txt")):
    host, name = line.split()
    machine[name] = host
per_uav, cpu = [], {"ground_station": 0.0, "operator_station": 0.0, "drone_link": 0.0}
first_target = []  # per UAV: seconds from its operator's first cycle to its first /uav/target
for k in range(1, uavs + 1):
    try:
        per_uav.append(json.loads(open(os.path.join(out, "uav%d.json" % k)).read().strip().splitlines()[-1]))
    except (OSError, ValueError, IndexError):
        per_uav.append({"error": "no result (see uav%d.log)" % k})
    for f in glob.glob(os.path.join(out, "uav%d" % k, "stats", "*.json")):
        try:
            s = json.load(open(f))
        except ValueError:
            continue
        cpu[machine.get(s.get("node"), "ground_station")] += s.get("cpu_s", 0.0)
        if s.get("node") == "operator_sim":
            first_target.append(s.get("first_target_after_s", -1))
ok = [r for r in per_uav if "error" not in r]
total = {}
for key in ("trials", "reached", "collisions", "help_requests", "operator_interventions", "redefined", "blocked",
            "as_expected"):
    total[key] = sum(r.get(key, 0) for r in ok)
for key in ("min_clearance_m", "min_gap_m"):
    values = [r[key] for r in ok if isinstance(r.get(key), (int, float)) and r[key] >= 0]  # -1: never flew
    total[key] = min(values) if values else None
if any("min_separation_m" in r for r in ok):  # a shared room: the UAVs saw each other
    total["uav_contacts"] = sum(r.get("uav_contacts", 0) for r in ok)
    total["min_separation_m"] = min(r["min_separation_m"] for r in ok if "min_separation_m" in r)
times = [(r["mean_time_to_target_s"], r.get("reached", 0)) for r in ok if r.get("reached")]
total["mean_time_to_target_s"] = round(sum(t * n for t, n in times) / sum(n for _, n in times), 2) if times else None
total["uav_radius_m"] = ok[0].get("uav_radius_m") if ok else None
total["uavs"] = uavs
total["operator_per_uav"] = not one_operator
total["shared_room"] = shared_room
if one_operator:
    try:
        s = json.load(open(os.path.join(out, "operator_sim_stats.json")))
        cpu["operator_station"] += s.get("cpu_s", 0.0)
        first_target = s.get("first_target_after_s_per_uav", [])
        total["operator"] = {"services": s.get("services"), "reselections": s.get("reselections"),
                             "first_target_s": first_target}
        if devices:
            total["operator"]["station_taps"] = s.get("station_taps")
    except (OSError, ValueError):
        total["operator"] = {"error": "no statistics (see operator_sim.log)"}
if devices:  # the operator station: what its router gave to which UAV
    station = {}
    for name in ("supervision_router", "xsens_driver", "myo_driver"):
        try:
            s = json.load(open(os.path.join(out, name + "_stats.json")))
        except (OSError, ValueError):
            station[name] = {"error": "no statistics (see %s.log)" % name}
            continue
        cpu["operator_station"] += s.get("cpu_s", 0.0)
        if name == "supervision_router":
            for key in ("supervised", "switches", "gestures_routed", "myo_routed", "hands_routed", "cues_forwarded",
                        "requests_refused"):
                station[key] = s.get(key)
    total["station"] = station
total["per_uav"] = per_uav
try:
    total["link_outage"] = json.load(open(os.path.join(out, "link_outage.json")))
except (OSError, ValueError):
    pass
total["load"] = {"wall_s": round(wall, 2),
                 "cpu_per_s": {m: round(c / wall, 3) for m, c in cpu.items()},
                 "link_kB_per_s": links,
                 "first_target_s": {"max": max(first_target) if first_target and min(first_target) >= 0 else None,
                                    "per_uav": first_target}}
print(json.dumps(total, separators=(",", ":")))
PY
[ "$rc" = 0 ] || echo "fleet_experiment: FAILED (details in $out)" >&2
exit "$rc"
