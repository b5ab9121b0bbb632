# The launch manifest: which components a run starts, in order, with which arguments and
# parameter file. Read by the launch scripts (through install/bin/bilateral_launch_plan), the
# system tests and bench_latency (through the same loader, bilateral_app/launch_manifest.hpp).
#   host:     the machine it runs on: ground_station (default), operator_station or drone_link
#             (docs/deployment.md; run_scenario.sh --test-hosts places each on its test host)
#   stage:    devices (started first: the drivers of the drone and the mocap) or system (default)
#   hardware: the modes that start the entry (sim, emulated, real; default: every mode)
#   operator: the operator profiles that start it (attentive, slow, absent, human; default: all)
#   needs:    the operator's real devices it serves (xsens, myo): started only when in use
#   config:   false when the component reads no parameter file (default: --config DIR/NAME.yaml)
#   args:     its arguments; {scenario} {trials} {seed} {operator} {disturbance} are the run's,
#             {drone_ip} {motive_host} {xsens_port} {myo_host} {myo_port} the command line's
#   args_in:  extra arguments in one hardware mode
# Started by the scripts themselves, not here: the recorder (first), the device emulators and
# the armband simulator (they are not components), the GUI, and mission_monitor (last; its
# output is the run's result).
components:
  - name: uav_sim
    host: drone_link
    hardware: [sim]
    args: [--scenario, "{scenario}", --disturbance, "{disturbance}", --trials, "{trials}", --seed, "{seed}"]
  - name: ardrone_driver
    host: drone_link
    stage: devices
    hardware: [emulated]
    config: false
    args: [--host, 127.0.0.1, --takeoff]
  - name: optitrack_driver
    host: drone_link
    stage: devices
    hardware: [emulated]
    config: false
    args: [--server, 127.0.0.1, --bind, 127.0.0.1]
  - name: xsens_driver
    host: operator_station
    stage: devices
    hardware: [emulated]
    config: false
    args: [--bind, 127.0.0.1, --port, "9763"]
  - name: myo_driver
    host: operator_station
    stage: devices
    hardware: [emulated]
    config: false
    args: [--host, 127.0.0.1, --port, "5000"]
  # The real drone stays landed until the mocap state arrives (the script asks for take-off).
  - name: ardrone_driver
    host: drone_link
    stage: devices
    hardware: [real]
    config: false
    args: [--host, "{drone_ip}"]
  - name: optitrack_driver
    host: drone_link
    stage: devices
    hardware: [real]
    config: false
    args: [--server, "{motive_host}"]
  # A person's suit and armband (--operator human --xsens / --myo HOST).
  - name: xsens_driver
    host: operator_station
    needs: [xsens]
    config: false
    args: [--bind, 0.0.0.0, --port, "{xsens_port}"]
  - name: myo_driver
    host: operator_station
    needs: [myo]
    config: false
    args: [--host, "{myo_host}", --port, "{myo_port}"]
  - name: path_generator
    args: [--scenario, "{scenario}"]
  - name: setpoint_selector
    args: [--scenario, "{scenario}"]
  - name: position_controller
    args: [--scenario, "{scenario}"]
  - name: parameter_handler
    args: [--scenario, "{scenario}"]
  - name: task_manager
  - name: feedback_generator
  - name: operator_sim
    host: operator_station
    operator: [attentive, slow, absent]
    args: [--scenario, "{scenario}", --operator, "{operator}", --trials, "{trials}", --seed, "{seed}"]
    args_in:
      emulated: [--devices, --device-host, 127.0.0.1, --mvn-port, "9763", --myo-port, "5000"]
