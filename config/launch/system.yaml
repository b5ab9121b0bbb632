# The launch manifest: which components a run starts, in order, with which arguments and
# parameter file. Read by the launch scripts (through install/bin/bilateral_launch_plan), the
# system tests and bench_latency (through the same loader, bilateral_app/launch_manifest.hpp).
#   hardware: the modes that start the entry (sim, emulated, real; default: every mode)
#   operator: the operator profiles that start it (attentive, slow, absent, human; default: all)
#   config:   false when the component reads no parameter file (default: --config DIR/NAME.yaml)
#   args:     its arguments; {scenario} {trials} {seed} {operator} {disturbance} are the run's
#   args_in:  extra arguments in one hardware mode
# Started by the scripts themselves, not here: the recorder (first), the device emulators and
# the real-hardware drivers (their addresses come from the command line), the GUI, and
# mission_monitor (last; its output is the run's result).
components:
  - name: uav_sim
    hardware: [sim]
    args: [--scenario, "{scenario}", --disturbance, "{disturbance}", --trials, "{trials}", --seed, "{seed}"]
  - name: ardrone_driver
    hardware: [emulated]
    config: false
    args: [--host, 127.0.0.1, --takeoff]
  - name: optitrack_driver
    hardware: [emulated]
    config: false
    args: [--server, 127.0.0.1, --bind, 127.0.0.1]
  - name: xsens_driver
    hardware: [emulated]
    config: false
    args: [--bind, 127.0.0.1, --port, "9763"]
  - name: myo_driver
    hardware: [emulated]
    config: false
    args: [--host, 127.0.0.1, --port, "5000"]
  - name: path_generator
    args: [--scenario, "{scenario}"]
  - name: setpoint_selector
    args: [--scenario, "{scenario}"]
  - name: position_controller
  - name: parameter_handler
    args: [--scenario, "{scenario}"]
  - name: task_manager
  - name: feedback_generator
  - name: operator_sim
    operator: [attentive, slow, absent]
    args: [--scenario, "{scenario}", --operator, "{operator}", --trials, "{trials}", --seed, "{seed}"]
    args_in:
      emulated: [--devices, --device-host, 127.0.0.1, --mvn-port, "9763", --myo-port, "5000"]
