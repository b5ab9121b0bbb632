# The experiment of the thesis (paper VII-B): a 5 x 6 m room, two walls in the centre with a
# 0.7 m opening between them (slightly wider than the 0.52 m AR.Drone), r_s in 12 discrete
# steps between 0.31 and 0.62 m, targets on the other side of the walls.
name: door
map:
  bounds: {min: [0.0, 0.0], max: [5.0, 6.0]}
  resolution: 0.05          # planning grid, metres
  bounds_are_walls: true    # the room's walls are obstacles
  obstacles:                # line segments [[x1, y1], [x2, y2]], metres, frame "map" (ENU)
    - [[0.0, 3.0], [2.15, 3.0]]
    - [[2.85, 3.0], [5.0, 3.0]]
start: [2.5, 1.2, 1.0]      # x, y, z of the UAV at take-off (trial 1 of a single-trial run)
targets:                    # the operator's targets, in order (single-trial run: the first)
  - [2.5, 4.8]
  - [1.5, 1.2]
safety_distance: {r_i: 0.31, r_o: 0.62, levels: 12}
uav_radius: 0.26
trial_timeout_s: 60         # a trial that has not reached its target by then failed
# --trials N: random start/target pairs on opposite sides of the walls, alternating sides;
# each trial starts where the previous one ended (as the 22 trials of the thesis).
trial_regions:
  - {min: [0.9, 0.9], max: [4.1, 2.0]}   # below the walls
  - {min: [0.9, 4.0], max: [4.1, 5.1]}   # above the walls
