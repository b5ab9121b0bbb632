# setpoint_selector: the values of its parameters. Each key's default, range, unit and meaning are in
# its table: install/bin/bilateral_params --component setpoint_selector (or setpoint_selector --help, docs/components.md).
# Override one at launch with --param setpoint_selector.KEY=VALUE.
rate_hz: 50
r_max: 0.6
target_tolerance: 0.10
blocked_time: 2.0
progress_epsilon: 0.05
help_repeat_period: 3.0
help_clear_distance: 0.3
relocation_margin: 0.005
state_timeout: 0.07
breach_warnings: true
# A fleet: the other UAVs (/fleet/position) as obstacles of the line of sight and the relocation.
keep_apart: true
fleet_timeout: 0.5
