# parameter_handler: the values of its parameters. Each key's default, range, unit and meaning are in
# its table: install/bin/bilateral_params --component parameter_handler (or parameter_handler --help, docs/components.md).
# Override one at launch with --param parameter_handler.KEY=VALUE.
initial_level: -1
roll_steps_per_level: 1
invert_roll: false
