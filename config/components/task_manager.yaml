# task_manager: the values of its parameters. Each key's default, range, unit and meaning are in
# its table: install/bin/bilateral_params --component task_manager (or task_manager --help, docs/components.md).
# Override one at launch with --param task_manager.KEY=VALUE.
hand_timeout: 0.5
hand_to_map:
  offset: [0.0, 0.0]
  scale: 1.0
  yaw: 0.0
