# parameter_handler: r_i, r_o and the number of levels come from the scenario.
initial_level: -1          # -1 = top level (r_o), conservative; 0 = r_i
roll_steps_per_level: 1    # quantised Myo roll steps (0..18) per level
invert_roll: false         # false: rolling to a higher roll value lowers r_s
