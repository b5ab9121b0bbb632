# Environment 1: a 2 m long, 0.8 m wide corridor is the only way from the lower to the upper
# part of a 6 x 6 m room. Its half-width (0.4 m) is below r_o, so the UAV asks for help at its
# entrance; the operator lowers r_s to at most 0.395 m (level 3) for the whole corridor and
# raises it again after the exit.
name: corridor
map:
  bounds: {min: [0.0, 0.0], max: [6.0, 6.0]}
  resolution: 0.05
  bounds_are_walls: true
  obstacles:
    - [[0.0, 2.0], [2.6, 2.0]]
    - [[2.6, 2.0], [2.6, 4.0]]
    - [[3.4, 2.0], [6.0, 2.0]]
    - [[3.4, 2.0], [3.4, 4.0]]
start: [3.0, 1.0, 1.0]
targets:
  - [3.0, 5.2]
  - [1.5, 1.0]
safety_distance: {r_i: 0.31, r_o: 0.62, levels: 12}
uav_radius: 0.26
trial_timeout_s: 90
trial_regions:
  - {min: [0.9, 0.7], max: [5.1, 1.3]}
  - {min: [0.9, 4.8], max: [5.1, 5.2]}
