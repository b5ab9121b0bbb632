# feedback_generator: the values of its parameters. Each key's default, range, unit and meaning are in
# its table: install/bin/bilateral_params --component feedback_generator (or feedback_generator --help, docs/components.md).
# Override one at launch with --param feedback_generator.KEY=VALUE.
period: 3.0
intensity: 255
tick_hz: 20
cue_codes: [1, 4, 5, 7]
