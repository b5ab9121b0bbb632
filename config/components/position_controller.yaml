# position_controller: PD to the AR.Drone cmd_vel convention (docs/components.md).
kp: 2.0               # 1/s^2, desired acceleration per metre of error
kd: 2.2               # 1/s, damping per m/s
euler_angle_max: 0.21 # rad, must match the drone's configured maximum tilt
altitude: 1.0         # elevation setpoint, metres
kz: 1.0               # 1/s
vz_max: 0.7           # m/s at linear.z = 1
yaw_ref: 0.0          # rad
k_yaw: 1.5            # 1/s
yaw_rate_max: 1.75    # rad/s at angular.z = 1
trigger: setpoint     # setpoint: cmd_vel on each setpoint with the latest state (the thesis's order);
                      # state: on a state sample with the latest setpoint (one hop fewer; see
                      # docs/performance.md for why it is not the default on a 2-core host)
rate_hz: 50           # trigger state: at most this often
timeout: 0.2          # seconds without setpoint or state before commanding hover
watchdog_hz: 50
