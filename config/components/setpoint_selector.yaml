# setpoint_selector: line-of-sight setpoint selection (paper IV-A, Algorithm 1).
rate_hz: 50               # setpoint rate (computed on the state sample that makes it due)
r_max: 0.6                # R_max: largest distance x_c -> x_sp, metres
target_tolerance: 0.10    # metres
blocked_time: 2.0         # seconds without progress before asking for help
progress_epsilon: 0.05    # metres of progress that reset the no-progress timer
help_repeat_period: 3.0   # seconds between repeated help requests while blocked
relocation_margin: 0.005  # x_c is relocated this far outside the r_s border, metres
state_timeout: 0.2        # seconds without /uav/state before hovering with STATE_LOST
breach_warnings: true     # publish SAFETY_DISTANCE_BREACHED when d_obs(x_c) < r_s
