# A long 1.0 m corridor (8 x 1 m): nowhere is r_o = 0.62 m of clearance, so the UAV needs the
# operator's help from the start; random trials (--trials N) draw their starts and targets
# hard_clearance + reach_tolerance (0.46 m) from the walls, i.e. on the corridor's centre band.
name: corridor_1m
map:
  bounds: {min: [0.0, 0.0], max: [8.0, 1.0]}
  resolution: 0.05
  bounds_are_walls: true
  obstacles: []
start: [1.0, 0.5, 1.0]
targets:
  - [7.0, 0.5]
safety_distance: {r_i: 0.31, r_o: 0.62, levels: 12}
uav_radius: 0.26
trial_timeout_s: 90
trial_regions:
  - {min: [0.5, 0.3], max: [1.5, 0.7]}   # the west end
  - {min: [6.5, 0.3], max: [7.5, 0.7]}   # the east end
