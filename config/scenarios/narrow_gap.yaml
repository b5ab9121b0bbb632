# The door room with a 0.50 m opening: narrower than the 0.52 m UAV and than 2 hard_clearance
# (0.62 m), so it is a wall to the planner. The target behind it is unreachable and redefined
# (thesis III-C) to the closest reachable point at least hold_clearance (r_o) from every
# obstacle, which the UAV holds under the disturbance without help.
name: narrow_gap
map:
  bounds: {min: [0.0, 0.0], max: [5.0, 6.0]}
  resolution: 0.05
  bounds_are_walls: true
  obstacles:
    - [[0.0, 3.0], [2.25, 3.0]]
    - [[2.75, 3.0], [5.0, 3.0]]
start: [2.5, 1.2, 1.0]
targets:
  - [2.5, 4.8]
safety_distance: {r_i: 0.31, r_o: 0.62, levels: 12}
uav_radius: 0.26
trial_timeout_s: 60
expect: redefined
trial_regions:
  - {min: [0.9, 0.9], max: [4.1, 2.0]}   # below the walls
  - {min: [0.9, 4.0], max: [4.1, 5.1]}   # above the walls
