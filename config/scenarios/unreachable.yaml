# Environment 3: the target lies in a closed box (thesis III-C, Fig. 4 right): the path
# generator redefines x_t as the closest reachable node (least h) at least hold_clearance (r_o)
# from every obstacle and warns; the UAV flies there and holds it.
name: unreachable
map:
  bounds: {min: [0.0, 0.0], max: [5.0, 5.0]}
  resolution: 0.05
  bounds_are_walls: true
  obstacles:
    - [[3.0, 3.0], [4.2, 3.0]]
    - [[4.2, 3.0], [4.2, 4.2]]
    - [[4.2, 4.2], [3.0, 4.2]]
    - [[3.0, 4.2], [3.0, 3.0]]
start: [1.0, 1.0, 1.0]
targets:
  - [3.6, 3.6]
safety_distance: {r_i: 0.31, r_o: 0.62, levels: 12}
uav_radius: 0.26
trial_timeout_s: 40
expect: redefined
trial_regions:
  - {min: [0.8, 0.8], max: [2.0, 2.0]}
  - {min: [3.4, 3.4], max: [3.8, 3.8]}
