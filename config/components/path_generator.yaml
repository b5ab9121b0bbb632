# path_generator: A* on the travel-weight grid (paper III). r_i, r_o and the map come from the
# scenario file.
alpha: 49                   # eq. (2) scale factor, [0, 99]: centres paths between obstacles
beta: 50                    # eq. (2) offset, [1, 99 - alpha]: prefers detours away from obstacles
chi: 0.99                   # admissibility factor of h, (0, 1]
rs_mode: aware              # Fig. 7: aware (of r_i, r_o; default), influenced (by r_s), ignoring
allow_corner_cutting: false # diagonal steps past a blocked node
flight_height: 1.0          # z of the published path, metres
