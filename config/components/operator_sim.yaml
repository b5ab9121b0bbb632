# operator_sim: the simulated supervisor.
reaction_time:          # seconds from a help cue to the first gesture, per profile
  attentive: 1.0
  slow: 4.0             # (absent never reacts)
step_interval: 0.2      # seconds between one-level roll steps while lowering r_s
start_delay: 1.5        # seconds before the first target (discovery)
next_target_delay: 1.0  # seconds after "target reached" before the next target
target_input: gesture   # gesture (hand + fingers-spread) or click (/operator/select_target)
min_level: 0            # never lower r_s below this level
moved_on: 0.5           # stop lowering once x_p has moved on this far (the passage is open), metres
raise_distance: 1.0     # raise r_s once the UAV is this far from where it asked for help ...
                        # ... and clear of obstacles by more than r_o
myo_rate_hz: 10
hand_rate_hz: 100
