# uav_sim: the values of its parameters. Each key's default, range, unit and meaning are in
# its table: install/bin/bilateral_params --component uav_sim (or uav_sim --help, docs/components.md).
# Override one at launch with --param uav_sim.KEY=VALUE.
state_rate_hz: 100
physics_rate_hz: 200
cmd_timeout: 0.1
model:
  euler_angle_max: 0.21
  tau_tilt: 0.15
  drag: 0.35
  vz_max: 0.7
  tau_vz: 0.3
  yaw_rate_max: 1.75
  tau_yaw: 0.2
  disturbance_sigma: 0.04
  disturbance_tau: 0.4
  disturbance_intensity: 1.0
  wall_gain: 2.0
  wall_length: 0.4
