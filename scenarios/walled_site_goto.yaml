# yaml-language-server: $schema=../docs/uavsim.schema.json
# Across the walled site from its south-west to its north-east corner at 25 m, through the gap
# of each wall and round the blocks on the way: about 1.4 km over a grid of 1.15e8 cells at the
# default 1 m.
scenario:
  name: walled_site_goto
  world: ../worlds/walled_site.yaml
  mission: {type: goto, start: [20, 40, 25], goal: [1180, 760, 25]}
  planner: {type: astar, safety_radius: 2.0}
  trajectory: {max_speed: 5.0, max_accel: 2.0}
  sim: {max_time: 600, seed: 1}
  success: {goal_tolerance: 0.5, min_clearance: 0.5}
