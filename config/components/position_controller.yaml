# position_controller: the values of its parameters. Each key's default, range, unit and meaning are in
# its table: install/bin/bilateral_params --component position_controller (or position_controller --help, docs/components.md).
# Override one at launch with --param position_controller.KEY=VALUE.
kp: 2.0
kd: 2.2
euler_angle_max: 0.21
altitude: 1.0
kz: 1.0
vz_max: 0.7
yaw_ref: 0.0
k_yaw: 1.5
yaw_rate_max: 1.75
# Clearance-aware gains (docs/components.md): stiff enough near walls that a 1 m/s^2 gust, about
# twice the modelled wall turbulence at intensity 4, moves the UAV at most half its contact margin.
gust_accel: 1.0
kp_max: 8.0
# Overshoot prevention (docs/components.md): towards the nearest obstacle no faster than the UAV
# can stop, after stop_latency, braking at the tilt limit less gust_accel, before r_i.
approach_limit: true
stop_latency: 0.2
trigger: setpoint
rate_hz: 50
timeout: 0.08
watchdog_hz: 50
