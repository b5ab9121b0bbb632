# operator_sim: the values of its parameters. Each key's default, range, unit and meaning are in
# its table: install/bin/bilateral_params --component operator_sim (or operator_sim --help, docs/components.md).
# Override one at launch with --param operator_sim.KEY=VALUE.
reaction_time:
  attentive: 1.0
  slow: 4.0
step_interval: 0.2
start_delay: 1.5
next_target_delay: 1.0
confirm_timeout: 2.0
target_input: gesture
min_level: 0
moved_on: 0.5
raise_distance: 1.0
myo_rate_hz: 10
hand_rate_hz: 100
