# path_generator: the values of its parameters. Each key's default, range, unit and meaning are in
# its table: install/bin/bilateral_params --component path_generator (or path_generator --help, docs/components.md).
# Override one at launch with --param path_generator.KEY=VALUE.
alpha: 49
beta: 50
chi: 0.99
rs_mode: aware
allow_corner_cutting: false
flight_height: 1.0
# A fleet: this UAV's position for the others, and the others as obstacles (/fleet/position).
fleet_rate_hz: 50
keep_apart: true
fleet_timeout: 0.5
fleet_margin: 0.0
fleet_replan_distance: 0.1
fleet_replan_hz: 10
fleet_lookahead: 1.0
fleet_retreat: 1.0
