# Environment 2: two doors in series (0.7 m each, offset), 5 x 8 m. The operator lowers r_s
# for each door and raises it in between.
name: two_doors
map:
  bounds: {min: [0.0, 0.0], max: [5.0, 8.0]}
  resolution: 0.05
  bounds_are_walls: true
  obstacles:
    - [[0.0, 2.7], [1.15, 2.7]]
    - [[1.85, 2.7], [5.0, 2.7]]
    - [[0.0, 5.3], [3.15, 5.3]]
    - [[3.85, 5.3], [5.0, 5.3]]
start: [1.5, 1.2, 1.0]
targets:
  - [3.5, 6.8]
  - [1.5, 1.2]
safety_distance: {r_i: 0.31, r_o: 0.62, levels: 12}
uav_radius: 0.26
trial_timeout_s: 90
trial_regions:
  - {min: [0.9, 0.9], max: [4.1, 1.8]}
  - {min: [0.9, 6.3], max: [4.1, 7.1]}
