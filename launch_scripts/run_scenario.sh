#!/usr/bin/env bash
# Runs one scenario with every component as its own process and DDS participant, waits for the
# outcome, stops everything it started (by PID) on exit or Ctrl-C, and ends with one JSON line:
#   {"trials":N,"reached":R,"collisions":C,"min_clearance_m":D,"uav_radius_m":0.26,
#    "help_requests":H,"operator_interventions":I,"mean_time_to_target_s":T,"redefined":F,
#    "blocked":B,"min_gap_m":G,"outcome":"reached","expected":"reached","as_expected":N}
# (each key in docs/components.md). Exit code: 0 exactly when every trial ended as expected
# (the scenario's `expect`, or derived from the map) and no trial touched an obstacle; 1
# otherwise; 2 on a usage or configuration error (reported before anything starts).
#
# usage: launch_scripts/run_scenario.sh [options]
#   --environment NAME   door (default; the thesis's experiment), corridor (environment 1),
#                        two_doors (environment 2), unreachable (environment 3), narrow_gap
#                        (a 0.50 m opening: redefined), corridor_1m, any config/scenarios/NAME.yaml,
#                        or a .yaml path
#   --simulation         simulated UAV and operator (default)
#   --emulated-hardware  every driver in the loop, on loopback and the devices' standard ports:
#                        instead of uav_sim the AR.Drone + OptiTrack flight-lab emulator
#                        (5556/5554/1510/1511) with ardrone_driver and optitrack_driver; the
#                        simulated operator wears emulated devices (operator_sim --devices: an
#                        XSens MVN stream on 9763 and a Myo streamer on 5000) read by
#                        xsens_driver and myo_driver. One trial; the drone lands on request at
#                        the end (/uav/flight_command)
#   --real-drone IP      the real AR.Drone at IP (its own Wi-Fi: 192.168.1.1) with ardrone_driver,
#                        tracked by OptiTrack (optitrack_driver, --motive HOST, rigid body 1),
#                        instead of uav_sim. One trial; take-off on request once the mocap
#                        state arrives, land on request at the end (and on Ctrl-C)
#   --motive HOST        the Motive PC streaming NatNet unicast (with --real-drone)
#   --trials N           N random start/target pairs on opposite sides (default 1: the scenario's)
#   --seed N             seed of trial plan and disturbances (default 1)
#   --operator PROFILE   attentive (default), slow, absent: the simulated supervisor; or human:
#                        no simulated supervisor, a person uses the devices (--xsens, --myo)
#                        and/or the GUI (--gui, click a target)
#   --out DIR            output folder (default runs/<environment>-<date>)
#   --domain ID          ROS_DOMAIN_ID for this run (default $ROS_DOMAIN_ID or 0)
#   --profile NAME       DDS profile (default localhost)
#   --secure KEYSTORE    DDS Security: every process authenticated with its own identity of the
#                        keystore (launch_scripts/keystore.sh init) and allowed only its declared
#                        topics; --secure-encrypt also encrypts the payloads (docs/security.md);
#                        with --ns, a keystore made for that namespace (keystore.sh init --ns)
#   --disturbance X      disturbance intensity of the simulated UAV (default 1.0)
#   --param C.KEY=VALUE  override a component's parameter (repeatable; the keys, defaults and
#                        ranges: install/bin/bilateral_params), e.g. setpoint_selector.r_max=0.5
#   --trial-timeout S    per-trial limit in seconds (default: the scenario's trial_timeout_s)
#   --record             record every contract topic into DIR/recording.mcap (ros2 profile) and
#                        draw the thesis's Fig. 11/12 from it into DIR (the default)
#   --no-record          do not record (and draw nothing)
#   --gui                the operator GUI: a window when a display is available ($DISPLAY or
#                        QT_QPA_PLATFORM), otherwise headless frames in DIR/gui/ (5 per second)
#   --arduino            the real haptic armband: haptic_driver on --arduino-port (default
#                        /dev/ttyACM0) turns the haptic cues into vibrations
#   --armband-sim        the armband's firmware in simavr (haptic_sim) behind haptic_driver;
#                        the motor trace goes to DIR/armband_motors.csv
#   --xsens              the real XSens suit (with --operator human): xsens_driver listens on
#                        0.0.0.0:--xsens-port (default 9763; the thesis used 25114) for the MVN PC
#   --myo HOST           the real Myo (with --operator human): myo_driver polls the Myo
#                        streamer on HOST (the Windows PC) port --myo-port (default 5000)
#   --test-hosts         each component on the test host of its machine (the manifest's host:
#                        ground_station 10.77.0.1, operator_station .2, drone_link .3):
#                        network namespaces joined by veth pairs and a bridge, no default route,
#                        the static_peers profile with those addresses; created for the run and
#                        deleted on exit (root). Their names: DIR/test_hosts.txt
#   --link-outage HOST:AT:DURATION  with --test-hosts: HOST's link down AT seconds after the
#                        mission starts, for DURATION seconds (its carrier lost); the times in
#                        DIR/link_outage.json
#   --restart NAME:AT    the component NAME (of the system stage) stopped AT seconds after the
#                        mission starts (SIGTERM, by PID) and started again on its host with
#                        the same arguments: it rejoins from the latched topics (repeatable;
#                        its second life logs to logs/NAME.restarted.log, stats/NAME.restarted.json;
#                        the times in DIR/restarts.json, a line each)
#   --hosts-file FILE    run on test hosts that exist already (launch_scripts/fleet_experiment.sh
#                        makes them): lines "MACHINE NETNS ADDRESS" for ground_station,
#                        operator_station and drone_link; with --hosts-profiles PROFILES_XML
#                        (its static_peers profile lists their addresses; or --profile
#                        discovery_client: its servers' addresses)
#   --ns NAMESPACE       every topic of the run under this ROS namespace (/uav1/uav/state ...):
#                        several runs share one domain without seeing each other's samples
#   -h, --help
set -uo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
# The binaries: this checkout's install/ (launch_scripts/setup.sh), or, in a ROS 2 workspace
# whose install/setup.bash is sourced, wherever mission_monitor is on the PATH.
bin="$root/install/bin"
if [ ! -x "$bin/mission_monitor" ] && command -v mission_monitor >/dev/null 2>&1; then
  bin="$(dirname "$(command -v mission_monitor)")"
fi
hardware=sim drone_ip="" motive_host="" xsens=0 xsens_port=9763 myo_host="" myo_port=5000 armband="" arduino_port=/dev/ttyACM0 gui=0 record=1 trial_timeout="" env_name=door trials=1 seed=1 operator=attentive out="" profile=localhost disturbance=1.0
domain="${ROS_DOMAIN_ID:-0}"
param_args=()
secure="" secure_encrypt=0
test_hosts=0 outage="" hosts_file="" hosts_profiles="" ns="" restarts=()
usage() { awk 'NR > 1 && /^#/ {sub(/^# ?/, ""); print; next} NR > 1 {exit}' "$0"; }  # the header above
die() { echo "run_scenario: $*" >&2; exit 2; }
while [ $# -gt 0 ]; do
  case "$1" in
    --environment) env_name="${2:?--environment needs a value}"; shift ;;
    --simulation) hardware=sim ;;
    --emulated-hardware) hardware=emulated ;;
    --real-drone) hardware=real; drone_ip="${2:?--real-drone needs the address of the drone}"; shift ;;
    --motive) motive_host="${2:?--motive needs the address of the Motive PC}"; shift ;;
    --trials) trials="${2:?}"; shift ;;
    --seed) seed="${2:?}"; shift ;;
    --operator) operator="${2:?}"; shift ;;
    --out) out="${2:?}"; shift ;;
    --domain) domain="${2:?}"; shift ;;
    --profile) profile="${2:?}"; shift ;;
    --secure) secure="${2:?--secure needs a keystore directory}"; shift ;;
    --secure-encrypt) secure_encrypt=1 ;;
    --disturbance) disturbance="${2:?}"; shift ;;
    --param) param_args+=(--param "${2:?--param needs COMPONENT.KEY=VALUE}"); shift ;;
    --trial-timeout) trial_timeout="${2:?}"; shift ;;
    --record) record=1 ;;
    --no-record) record=0 ;;
    --gui) gui=1 ;;
    --arduino) armband=real ;;
    --arduino-port) arduino_port="${2:?}"; shift ;;
    --armband-sim) armband=sim ;;
    --xsens) xsens=1 ;;
    --xsens-port) xsens_port="${2:?}"; shift ;;
    --myo) myo_host="${2:?--myo needs the address of the streamer}"; shift ;;
    --myo-port) myo_port="${2:?}"; shift ;;
    --test-hosts) test_hosts=1 ;;
    --hosts-file) hosts_file="${2:?--hosts-file needs a file}"; shift ;;
    --hosts-profiles) hosts_profiles="${2:?--hosts-profiles needs a profiles file}"; shift ;;
    --ns) ns="${2:?--ns needs a namespace}"; shift ;;
    --link-outage) outage="${2:?--link-outage needs HOST:AT:DURATION}"; shift ;;
    --restart) restarts+=("${2:?--restart needs NAME:AT}"); shift ;;
    -h|--help) usage; exit 0 ;;
    *) die "unknown option '$1' (see --help)" ;;
  esac
  shift
done
case "$env_name" in
  *.yaml) scenario="$env_name"; env_name="$(basename "$env_name" .yaml)" ;;
  *) scenario="$root/config/scenarios/$env_name.yaml"
     [ -f "$scenario" ] || die "unknown environment '$env_name' (one of: $(cd "$root/config/scenarios" && ls *.yaml | sed 's/\.yaml$//' | tr '\n' ' ')or a .yaml file)" ;;
esac
[ -f "$scenario" ] || die "scenario file '$scenario' not found"
[[ "$trials" =~ ^[1-9][0-9]*$ ]] || die "--trials needs a positive integer"
[[ "$seed" =~ ^[0-9]+$ ]] || die "--seed needs a non-negative integer"
case "$operator" in attentive|slow|absent|human) ;; *) die "--operator must be attentive, slow, absent or human" ;; esac
if [ "$xsens" = 1 ] || [ -n "$myo_host" ]; then
  [ "$operator" = human ] || die "--xsens/--myo are the real devices of a human supervisor: add --operator human (--emulated-hardware emulates them)"
  [ "$hardware" != emulated ] || die "--xsens/--myo and --emulated-hardware exclude each other"
fi
if [ "$hardware" = emulated ]; then
  [ "$trials" = 1 ] || die "--emulated-hardware flies one trial (the scenario's start and first target)"
fi
if [ "$hardware" = real ]; then
  [ -n "$motive_host" ] || die "--real-drone needs --motive HOST (the OptiTrack PC) for the state feedback"
  [ "$trials" = 1 ] || die "--real-drone flies one trial (the scenario's start and first target)"
fi
[ -x "$bin/mission_monitor" ] || die "components not built: run launch_scripts/setup.sh first"
# Test hosts: one network namespace per machine of the manifest (launch_scripts/lib/test_hosts.sh).
host_index() { case "$1" in ground_station) echo 1 ;; operator_station) echo 2 ;; drone_link) echo 3 ;; *) return 1 ;; esac; }
outage_host="" outage_at="" outage_for=""
if [ -n "$outage" ]; then
  [ "$test_hosts" = 1 ] || die "--link-outage needs --test-hosts"
  IFS=: read -r outage_host outage_at outage_for <<< "$outage"
  host_index "$outage_host" > /dev/null || die "--link-outage $outage: the host must be ground_station, operator_station or drone_link"
  [[ "$outage_at" =~ ^[0-9]+(\.[0-9]+)?$ && "$outage_for" =~ ^[0-9]+(\.[0-9]+)?$ ]] ||
    die "--link-outage $outage: AT and DURATION must be seconds"
fi
if [ -n "$hosts_file" ]; then
  [ "$test_hosts" = 0 ] || die "--hosts-file and --test-hosts exclude each other (--test-hosts makes its own)"
  [ -r "$hosts_file" ] || die "--hosts-file $hosts_file: cannot read it"
  [ -n "$hosts_profiles" ] && [ -r "$hosts_profiles" ] || die "--hosts-file needs --hosts-profiles PROFILES_XML"
  for h in ground_station operator_station drone_link; do
    awk -v h="$h" '$1 == h {found = 1} END {exit !found}' "$hosts_file" || die "--hosts-file $hosts_file: no line for $h"
  done
  [ "$(id -u)" = 0 ] || die "--hosts-file needs root (ip netns exec)"
  case "$profile" in
    localhost) profile=static_peers ;;  # the default on test hosts
    static_peers|discovery_client) ;;
    *) die "--hosts-file takes the static_peers (default) or discovery_client profile of --hosts-profiles" ;;
  esac
elif [ -n "$hosts_profiles" ]; then
  die "--hosts-profiles needs --hosts-file"
fi
# A namespace is checked by the components' own rule (bilateral_topic list resolves the names
# without DDS), before anything starts.
if [ -n "$ns" ]; then
  ns_error="$("$bin/bilateral_topic" list --ns "$ns" 2>&1 >/dev/null)" || die "--ns '$ns': ${ns_error#bilateral_topic: error: }"
fi
# The keystore's permissions name the contract's topics as they are, without a namespace.
if [ -n "$secure" ]; then
  # The keystore's permissions name the topics under the namespace it was made for.
  ks_ns="$(cat "$secure/public/namespace" 2>/dev/null || true)"
  bare() { local x="${1#/}"; echo "${x%/}"; }
  [ "$(bare "$ks_ns")" = "$(bare "$ns")" ] ||
    die "--secure $secure: its permissions are for namespace '${ks_ns:-/}', not '${ns:-/}' (launch_scripts/keystore.sh init DIR${ns:+ --ns $ns})"
fi
if [ "$test_hosts" = 1 ]; then
  source "$root/launch_scripts/lib/test_hosts.sh"
  test_hosts_can_create || die "--test-hosts needs root and iproute2 (network namespaces)"
  [ "$profile" = localhost ] || die "--test-hosts uses the static_peers profile with the test hosts' addresses; drop --profile"
  [ "$hardware" != real ] || die "--test-hosts and --real-drone exclude each other"
  profile=static_peers
fi
# DDS Security: every participant of the run with its own enclave (each checks its files first).
sec_args=()
if [ -n "$secure" ]; then
  [ -d "$secure/enclaves" ] || die "--secure $secure: not a keystore (launch_scripts/keystore.sh init $secure)"
  sec_args=(--secure "$secure")
  [ "$secure_encrypt" = 1 ] && sec_args+=(--secure-encrypt)
elif [ "$secure_encrypt" = 1 ]; then
  die "--secure-encrypt needs --secure KEYSTORE"
fi
# The DDS options of every process (with --test-hosts: the derived profiles file, set below).
dds_args=(--profile "$profile")
ns_args=()
[ -n "$ns" ] && ns_args=(--ns "$ns")
on_host_of() { :; }  # the command prefix that runs a process on its host (none without --test-hosts)
topic_tool() { $(on_host_of ground_station) "$bin/bilateral_topic" "${dds_args[@]}" "${sec_args[@]}" ${secure:+--identity /run_scenario} "$@"; }
cfg_dir="$root/config/components"
export ROS_DOMAIN_ID="$domain"
# Everything is validated before anything starts, by the components' own loaders (--check:
# load, validate, exit; no DDS): one line per error naming the file, key and reason, exit 2.
# The scenario first (through the referee, which also builds the trial plan): when it is
# wrong, every component would say so again.
check_failed=0
check() {  # check NAME ARGS...
  local msg
  if ! msg="$("$bin/$1" --check "${dds_args[@]}" "${sec_args[@]}" "${@:2}" 2>&1 >/dev/null)"; then
    echo "${msg:-$1: invalid configuration}" | grep -v '^(see ' | head -3 >&2
    check_failed=1
  fi
}
monitor_check=(--scenario "$scenario" --trials "$trials" --seed "$seed" --operator "$operator")
[ -n "$trial_timeout" ] && monitor_check+=(--trial-timeout "$trial_timeout")
check mission_monitor "${monitor_check[@]}"
[ "$check_failed" = 0 ] || exit 2
# The components of this run: the launch manifest (config/launch/system.yaml) resolved for
# its mode, operator and options, one "NAME<TAB>ARGS..." line each, in start order.
device_args=()
[ "$xsens" = 1 ] && device_args+=(--device xsens)
[ -n "$myo_host" ] && device_args+=(--device myo)
plan_of() {  # plan_of STAGE: the manifest's lines of that stage
  "$bin/bilateral_launch_plan" --manifest "$root/config/launch/system.yaml" --scenario "$scenario" \
    --config-dir "$cfg_dir" --hardware "$hardware" --operator "$operator" --trials "$trials" --seed "$seed" \
    --disturbance "$disturbance" --stage "$1" --hosts --set "drone_ip=$drone_ip" --set "motive_host=$motive_host" \
    --set "xsens_port=$xsens_port" --set "myo_host=$myo_host" --set "myo_port=$myo_port" \
    "${device_args[@]}" "${param_args[@]}" 2>&1
}
devices_plan="$(plan_of devices)" || { echo "$devices_plan" | grep -v '^(see ' >&2; exit 2; }
system_plan="$(plan_of system)" || { echo "$system_plan" | grep -v '^(see ' >&2; exit 2; }
while IFS=$'\t' read -r -a entry; do
  if [ "${#entry[@]}" -gt 1 ]; then check "${entry[@]:1}"; fi
done <<< "$devices_plan"$'\n'"$system_plan"
[ "$check_failed" = 0 ] || exit 2
for r in "${restarts[@]}"; do
  [[ "$r" =~ ^([a-z_]+):([0-9]+([.][0-9]+)?)$ ]] || die "--restart $r: NAME:AT (AT in seconds)"
  awk -F'\t' -v n="${BASH_REMATCH[1]}" '$2 == n {found = 1} END {exit !found}' <<< "$system_plan" ||
    die "--restart $r: '${BASH_REMATCH[1]}' is not a component this run starts in its system stage"
done
[ -n "$out" ] || out="$root/runs/$env_name-$(date +%Y%m%d-%H%M%S)-$$"
mkdir -p "$out/logs" || die "cannot create $out"
unset ROS_DISCOVERY_SERVER
if [ "$test_hosts" = 1 ]; then
  test_hosts_create 3
  test_hosts_profiles "$root/config/dds/profiles.xml" "$out/test_hosts_profiles.xml"
  dds_args=(--profile static_peers --profiles-file "$out/test_hosts_profiles.xml")
  on_host_of() { echo "ip netns exec ${test_host[$(host_index "$1")]}"; }
  for h in ground_station operator_station drone_link; do
    echo "$h ${test_host[$(host_index "$h")]} 10.77.0.$(host_index "$h")" >> "$out/test_hosts.txt"
  done
elif [ -n "$hosts_file" ]; then
  dds_args=(--profile "$profile" --profiles-file "$hosts_profiles")
  on_host_of() { echo "ip netns exec $(awk -v h="$1" '$1 == h {print $2; exit}' "$hosts_file")"; }
  cp "$hosts_file" "$out/test_hosts.txt"
fi
dds_args+=("${ns_args[@]}")

pids=()
recorder_pid=""
stop_pid() {  # stop_pid PID GRACE_S: SIGTERM, wait up to GRACE_S, then SIGKILL
  local pid="$1" grace="$2" i
  kill -TERM "$pid" 2>/dev/null || { wait "$pid" 2>/dev/null; return 0; }
  for ((i = 0; i < grace * 10; i++)); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  kill -KILL "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
}
# Every component but the recorder, all at once: each reliable writer waits (at most 2 s) for
# its readers' acknowledgements before it exits, so the grace covers that.
stop_components() {
  local pid
  # The components a restart started again (children of its subshell, not of this shell).
  while read -r pid; do pids+=("$pid"); done < <(cat "$out/restarted_pids.txt" 2>/dev/null)
  rm -f "$out/restarted_pids.txt"
  for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null; done
  for pid in "${pids[@]}"; do stop_pid "$pid" 6; done
  pids=()
}
# The recorder last: nothing is publishing any more, so what it matched is in the file.
stop_recorder() {
  [ -n "$recorder_pid" ] || return 0
  stop_pid "$recorder_pid" 10
  recorder_pid=""
}
outage_pid=""
restart_pids=()
cleanup() {
  trap - EXIT INT TERM
  [ -n "$outage_pid" ] && stop_pid "$outage_pid" 1
  local p
  for p in "${restart_pids[@]}"; do stop_pid "$p" 1; done
  stop_components
  stop_recorder
  if [ "$test_hosts" = 1 ]; then test_hosts_cleanup; fi
}
trap cleanup EXIT
trap 'echo "run_scenario: interrupted" >&2; exit 130' INT TERM


mkdir -p "$out/stats"
start() {  # start HOST NAME ARGS...: one component on its host, logs in $out/logs/NAME.log, exit statistics in $out/stats
  local host="$1" name="$2"; shift 2
  $(on_host_of "$host") "$bin/$name" "${dds_args[@]}" "${sec_args[@]}" --stats "$out/stats/$name.json" "$@" > "$out/logs/$name.log" 2>&1 &
  pids+=("$!")
  echo "$name $!" >> "$out/pids.txt"
}
common=(--scenario "$scenario")
if [ "$record" = 1 ]; then
  # Started first and stopped last; SIGINT (a terminal's Ctrl-C) does not reach it, SIGTERM does.
  $(on_host_of ground_station) "$bin/recorder" "${dds_args[@]}" "${sec_args[@]}" --stats "$out/stats/recorder.json" --term-only --out "$out/recording.mcap" \
    > "$out/logs/recorder.log" 2>&1 &
  recorder_pid=$!
  echo "recorder $recorder_pid" >> "$out/pids.txt"
  # Its participant and readers exist once it logs "recording": every later writer matches it.
  for _ in $(seq 1 100); do grep -q "recording " "$out/logs/recorder.log" 2>/dev/null && break; sleep 0.05; done
  kill -0 "$recorder_pid" 2>/dev/null || die "the recorder did not start (see $out/logs/recorder.log)"
fi
echo "run_scenario: $env_name, $trials trial(s), operator $operator, domain $domain, output $out" >&2
if [ "$hardware" = emulated ]; then
  # The flight lab flies the scenario's room with uav_sim's model and disturbance: it crashes
  # into the same walls. Its drivers are in the manifest.
  $(on_host_of drone_link) "$bin/ardrone_emulator" --natnet-command-port 1510 --natnet-data-port 1511 --scenario "$scenario" \
    --config "$cfg_dir/uav_sim.yaml" --disturbance "$disturbance" --seed "$seed" > "$out/logs/ardrone_emulator.log" 2>&1 &
  pids+=("$!"); echo "ardrone_emulator $!" >> "$out/pids.txt"
fi
while IFS=$'\t' read -r -a entry; do
  if [ "${#entry[@]}" -gt 1 ]; then start "${entry[@]}"; fi
done <<< "$devices_plan"
if [ "$hardware" = real ]; then
  # The drone stays landed until the mocap state arrives; then the script asks for take-off.
  if topic_tool echo /uav/state --count 1 --timeout 10 > /dev/null 2>&1; then
    topic_tool pub /uav/flight_command '{command: 1, source: run_scenario}' \
      > "$out/logs/takeoff_request.log" 2>&1
    echo "run_scenario: mocap state arriving; take-off requested" >&2
  else
    die "no /uav/state from optitrack_driver within 10 s (Motive at $motive_host streaming rigid body 1?): not taking off"
  fi
fi
while IFS=$'\t' read -r -a entry; do
  if [ "${#entry[@]}" -gt 1 ]; then start "${entry[@]}"; fi
done <<< "$system_plan"
if [ "$armband" = sim ]; then
  $(on_host_of operator_station) "$bin/haptic_sim" --elf "$bin/../share/haptic_firmware/haptic_armband.elf" --pty "$out/armband_pty" \
    --trace "$out/armband_motors.csv" > "$out/logs/haptic_sim.log" 2>&1 &
  pids+=("$!"); echo "haptic_sim $!" >> "$out/pids.txt"
  for _ in $(seq 1 50); do [ -e "$out/armband_pty" ] && break; sleep 0.1; done
  start operator_station haptic_driver --port "$out/armband_pty"
elif [ "$armband" = real ]; then
  start operator_station haptic_driver --port "$arduino_port"
fi
if [ "$gui" = 1 ]; then
  if [ -n "${DISPLAY:-}" ] || [ -n "${QT_QPA_PLATFORM:-}" ]; then
    start operator_station gui "${common[@]}" --snapshot "$out/gui_last.png"
  else
    mkdir -p "$out/gui"
    start operator_station gui "${common[@]}" --headless --rate 5 --frames-dir "$out/gui" --snapshot "$out/gui_last.png"
  fi
fi
monitor_args=("${common[@]}" --trials "$trials" --seed "$seed" --operator "$operator" --out "$out")
[ -n "$trial_timeout" ] && monitor_args+=(--trial-timeout "$trial_timeout")
$(on_host_of ground_station) "$bin/mission_monitor" "${dds_args[@]}" "${sec_args[@]}" --stats "$out/stats/mission_monitor.json" "${monitor_args[@]}" > "$out/result.json" 2> >(trap "" INT; exec tee "$out/logs/mission_monitor.log" >&2) &
monitor=$!
pids+=("$monitor")
if [ -n "$outage_host" ]; then
  # The fault: the host's port on the bridge down (its carrier lost), then up again.
  (
    sleep "$outage_at"
    k=$(host_index "$outage_host")
    down=$(date +%s.%N); test_hosts_set_link "$k" down
    sleep "$outage_for"
    up=$(date +%s.%N); test_hosts_set_link "$k" up
    echo "{\"host\":\"$outage_host\",\"down_at\":$down,\"up_at\":$up}" > "$out/link_outage.json"
  ) &
  outage_pid=$!
fi
for r in "${restarts[@]}"; do
  # The fault: one component stopped by its PID, then the same command again on the same host.
  (
    name="${r%%:*}" at="${r#*:}"
    sleep "$at"
    pid=$(awk -v n="$name" '$1 == n {p = $2} END {print p}' "$out/pids.txt")
    killed=$(date +%s.%N)
    stop_pid "$pid" 6
    IFS=$'\t' read -r -a entry < <(awk -F'\t' -v n="$name" '$2 == n {print; exit}' <<< "$system_plan")
    $(on_host_of "${entry[0]}") "$bin/$name" "${dds_args[@]}" "${sec_args[@]}" --stats "$out/stats/$name.restarted.json" \
      "${entry[@]:2}" > "$out/logs/$name.restarted.log" 2>&1 &
    echo "$!" >> "$out/restarted_pids.txt"
    echo "{\"name\":\"$name\",\"pid\":$pid,\"stopped_at\":$killed,\"started_at\":$(date +%s.%N),\"new_pid\":$!}" >> "$out/restarts.json"
  ) &
  restart_pids+=("$!")
done
wait "$monitor"
rc=$?
if [ "$hardware" = emulated ] || [ "$hardware" = real ]; then
  # Land on request (not by stopping the driver), and confirm it from the drone's navdata.
  topic_tool pub /uav/flight_command '{command: 2, source: run_scenario}' \
    > "$out/logs/land_request.log" 2>&1
  landed=0
  for _ in $(seq 1 10); do
    if topic_tool echo /uav/drone_status --json --count 1 --timeout 2 2>/dev/null \
        | grep -q '"state":2,'; then landed=1; break; fi
    sleep 0.5
  done
  if [ "$landed" = 1 ]; then echo "run_scenario: landed on request (drone_status: landed)" >&2
  else echo "run_scenario: the drone did not report landed within 10 s of the land request" >&2; fi
fi
# A component that died early is an error worth seeing.
for log in "$out"/logs/*.log; do
  if grep -q "error:" "$log"; then echo "run_scenario: errors in $(basename "$log"):" >&2; grep "error:" "$log" | head -3 >&2; fi
done
# Everything but the recorder stops first, then the recorder (the order of the recording's
# completeness: the last TARGET_REACHED is in the file). A restart still pending is not done.
for p in "${restart_pids[@]}"; do stop_pid "$p" 1; done
restart_pids=()
stop_components
stop_recorder
if [ "$record" = 1 ]; then
  "$bin/bilateral_plots" "$out/recording.mcap" --scenario "$scenario" --out "$out" > "$out/plots.json" 2> "$out/logs/plots.log" \
    || echo "run_scenario: plotting failed (see $out/logs/plots.log)" >&2
  if grep -q '"lost_reliable":[1-9]' "$out/recording.summary.json" 2>/dev/null; then
    echo "run_scenario: the recording misses samples of reliable topics (see $out/recording.summary.json)" >&2
  fi
fi
[ "$rc" -eq 0 ] || echo "run_scenario: FAILED (details in $out)" >&2
cat "$out/result.json"
exit "$rc"
