#!/usr/bin/env bash
# Runs one scenario with every component as its own process and DDS participant, waits for the
# outcome, stops everything it started (by PID) on exit or Ctrl-C, and ends with one JSON line:
#   {"trials":N,"reached":R,"collisions":C,"min_clearance_m":D,"uav_radius_m":0.26,
#    "help_requests":H,"operator_interventions":I,"mean_time_to_target_s":T}
# Exit code: 0 when every trial reached its target without collision, 1 otherwise, 2 on usage.
#
# usage: launch_scripts/run_scenario.sh [options]
#   --environment NAME   door (default; the thesis's experiment), corridor (environment 1),
#                        two_doors (environment 2), unreachable (environment 3), or a .yaml path
#   --simulation         simulated UAV and operator (default)
#   --emulated-hardware  instead of uav_sim: the AR.Drone and OptiTrack emulators (one flight-lab
#                        process on loopback, standard ports 5556/5554/1510/1511) with
#                        ardrone_driver and optitrack_driver in the loop (one trial)
#   --trials N           N random start/target pairs on opposite sides (default 1: the scenario's)
#   --seed N             seed of trial plan and disturbances (default 1)
#   --operator PROFILE   attentive (default), slow, absent
#   --out DIR            output folder (default runs/<environment>-<date>)
#   --domain ID          ROS_DOMAIN_ID for this run (default $ROS_DOMAIN_ID or 0)
#   --profile NAME       DDS profile (default localhost)
#   --disturbance X      disturbance intensity of the simulated UAV (default 1.0)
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
#   --xsens, --myo       the thesis's switches for the XSens suit and the Myo: not wired into
#                        the launch yet (the XSens driver does not exist yet; install/bin/myo_driver
#                        does, and runs on its own against a Myo streamer)
#   -h, --help
set -uo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="$root/install/bin"
hardware=sim armband="" arduino_port=/dev/ttyACM0 gui=0 record=1 trial_timeout="" env_name=door trials=1 seed=1 operator=attentive out="" profile=localhost disturbance=1.0
domain="${ROS_DOMAIN_ID:-0}"
usage() { sed -n '2,25p' "$0" | sed 's/^# \{0,1\}//'; }
die() { echo "run_scenario: $*" >&2; exit 2; }
while [ $# -gt 0 ]; do
  case "$1" in
    --environment) env_name="${2:?--environment needs a value}"; shift ;;
    --simulation) hardware=sim ;;
    --emulated-hardware) hardware=emulated ;;
    --trials) trials="${2:?}"; shift ;;
    --seed) seed="${2:?}"; shift ;;
    --operator) operator="${2:?}"; shift ;;
    --out) out="${2:?}"; shift ;;
    --domain) domain="${2:?}"; shift ;;
    --profile) profile="${2:?}"; shift ;;
    --disturbance) disturbance="${2:?}"; shift ;;
    --trial-timeout) trial_timeout="${2:?}"; shift ;;
    --record) record=1 ;;
    --no-record) record=0 ;;
    --gui) gui=1 ;;
    --arduino) armband=real ;;
    --arduino-port) arduino_port="${2:?}"; shift ;;
    --armband-sim) armband=sim ;;
    --xsens|--myo)
      die "$1 is not wired into the launch yet (issue 5): run without it (myo_driver runs on its own: install/bin/myo_driver --help)" ;;
    -h|--help) usage; exit 0 ;;
    *) die "unknown option '$1' (see --help)" ;;
  esac
  shift
done
case "$env_name" in
  door|corridor|two_doors|unreachable) scenario="$root/config/scenarios/$env_name.yaml" ;;
  *.yaml) scenario="$env_name"; env_name="$(basename "$env_name" .yaml)" ;;
  *) die "unknown environment '$env_name' (door, corridor, two_doors, unreachable or a .yaml file)" ;;
esac
[ -f "$scenario" ] || die "scenario file '$scenario' not found"
[[ "$trials" =~ ^[1-9][0-9]*$ ]] || die "--trials needs a positive integer"
[[ "$seed" =~ ^[0-9]+$ ]] || die "--seed needs a non-negative integer"
case "$operator" in attentive|slow|absent) ;; *) die "--operator must be attentive, slow or absent" ;; esac
[ -x "$bin/mission_monitor" ] || die "components not built: run launch_scripts/setup.sh first"
[ -n "$out" ] || out="$root/runs/$env_name-$(date +%Y%m%d-%H%M%S)-$$"
mkdir -p "$out/logs" || die "cannot create $out"
export ROS_DOMAIN_ID="$domain"
unset ROS_DISCOVERY_SERVER

pids=()
cleanup() {
  trap - EXIT INT TERM
  for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 1 30); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
  done
}
trap cleanup EXIT
trap 'echo "run_scenario: interrupted" >&2; exit 130' INT TERM

# A per-run copy of the simulator's config carries the disturbance intensity.
uav_cfg="$out/uav_sim.yaml"
sed "s/^\(  disturbance_intensity:\).*/\1 $disturbance/" "$root/config/components/uav_sim.yaml" > "$uav_cfg"

start() {  # start NAME ARGS...: one component, logs in $out/logs/NAME.log
  local name="$1"; shift
  "$bin/$name" --profile "$profile" "$@" > "$out/logs/$name.log" 2>&1 &
  pids+=("$!")
  echo "$name $!" >> "$out/pids.txt"
}
common=(--scenario "$scenario")
if [ "$record" = 1 ]; then
  start recorder --out "$out/recording.mcap"
  sleep 0.5  # let it join before the latched map and first samples appear
fi
echo "run_scenario: $env_name, $trials trial(s), operator $operator, domain $domain, output $out" >&2
if [ "$hardware" = emulated ]; then
  [ "$trials" = 1 ] || die "--emulated-hardware flies one trial (the scenario's start and first target)"
  read -r sx sy < <(python3 -c "import re,sys; m=re.search(r'^start:\s*\[([^,\]]+),([^,\]]+)', open(sys.argv[1]).read(), re.M); print(m.group(1), m.group(2))" "$scenario") \
    || die "cannot read start: from $scenario"
  "$bin/ardrone_emulator" --natnet-command-port 1510 --natnet-data-port 1511 --start-x "$sx" --start-y "$sy" \
    > "$out/logs/ardrone_emulator.log" 2>&1 &
  pids+=("$!"); echo "ardrone_emulator $!" >> "$out/pids.txt"
  start ardrone_driver --host 127.0.0.1 --takeoff
  start optitrack_driver --server 127.0.0.1 --bind 127.0.0.1
else
  start uav_sim "${common[@]}" --config "$uav_cfg" --trials "$trials" --seed "$seed"
fi
start path_generator "${common[@]}" --config "$root/config/components/path_generator.yaml"
start setpoint_selector "${common[@]}" --config "$root/config/components/setpoint_selector.yaml"
start position_controller --config "$root/config/components/position_controller.yaml"
start parameter_handler "${common[@]}" --config "$root/config/components/parameter_handler.yaml"
start task_manager --config "$root/config/components/task_manager.yaml"
start feedback_generator --config "$root/config/components/feedback_generator.yaml"
start operator_sim "${common[@]}" --config "$root/config/components/operator_sim.yaml" \
  --operator "$operator" --trials "$trials" --seed "$seed"
if [ "$armband" = sim ]; then
  "$bin/haptic_sim" --elf "$root/install/share/haptic_firmware/haptic_armband.elf" --pty "$out/armband_pty" \
    --trace "$out/armband_motors.csv" > "$out/logs/haptic_sim.log" 2>&1 &
  pids+=("$!"); echo "haptic_sim $!" >> "$out/pids.txt"
  for _ in $(seq 1 50); do [ -e "$out/armband_pty" ] && break; sleep 0.1; done
  start haptic_driver --port "$out/armband_pty"
elif [ "$armband" = real ]; then
  start haptic_driver --port "$arduino_port"
fi
if [ "$gui" = 1 ]; then
  if [ -n "${DISPLAY:-}" ] || [ -n "${QT_QPA_PLATFORM:-}" ]; then
    start gui "${common[@]}" --snapshot "$out/gui_last.png"
  else
    mkdir -p "$out/gui"
    start gui "${common[@]}" --headless --rate 5 --frames-dir "$out/gui" --snapshot "$out/gui_last.png"
  fi
fi
monitor_args=("${common[@]}" --trials "$trials" --seed "$seed" --out "$out")
[ -n "$trial_timeout" ] && monitor_args+=(--trial-timeout "$trial_timeout")
"$bin/mission_monitor" --profile "$profile" "${monitor_args[@]}" > "$out/result.json" 2> >(tee "$out/logs/mission_monitor.log" >&2) &
monitor=$!
pids+=("$monitor")
wait "$monitor"
rc=$?
# A component that died early is an error worth seeing.
for log in "$out"/logs/*.log; do
  if grep -q "error:" "$log"; then echo "run_scenario: errors in $(basename "$log"):" >&2; grep "error:" "$log" | head -3 >&2; fi
done
if [ "$record" = 1 ]; then
  # Stop the recorder first so the file gets its summary, then draw Fig. 11/12.
  for i in "${!pids[@]}"; do
    if grep -q "^recorder ${pids[$i]}\$" "$out/pids.txt"; then
      kill -TERM "${pids[$i]}" 2>/dev/null; wait "${pids[$i]}" 2>/dev/null
    fi
  done
  "$bin/bilateral_plots" "$out/recording.mcap" --scenario "$scenario" --out "$out" > "$out/plots.json" 2> "$out/logs/plots.log" \
    || echo "run_scenario: plotting failed (see $out/logs/plots.log)" >&2
fi
[ "$rc" -eq 0 ] || echo "run_scenario: FAILED (details in $out)" >&2
cat "$out/result.json"
exit "$rc"
