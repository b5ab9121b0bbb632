# uav_sim: the simulated AR.Drone (core/quadrotor_model.hpp). The map and start come from the
# scenario; the UAV radius too.
state_rate_hz: 100      # /uav/state rate
physics_rate_hz: 200    # model integration rate
cmd_timeout: 0.3        # seconds without /uav/cmd_vel before the drone hovers by itself
model:
  euler_angle_max: 0.21 # rad at |linear.x| = 1
  tau_tilt: 0.15        # s, attitude lag
  drag: 0.35            # 1/s
  vz_max: 0.7           # m/s
  tau_vz: 0.3           # s
  yaw_rate_max: 1.75    # rad/s
  tau_yaw: 0.2          # s
  disturbance_sigma: 0.04     # m/s^2, standard deviation of the disturbance in open space
  disturbance_tau: 0.4        # s, its correlation time
  disturbance_intensity: 1.0  # scale (the Monte Carlo sweep varies this)
  wall_gain: 2.0              # near a wall the sigma grows to (1 + wall_gain) x ...
  wall_length: 0.4            # ... decaying with exp(-d_obs / wall_length), metres
