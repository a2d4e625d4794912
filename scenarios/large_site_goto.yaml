# yaml-language-server: $schema=../docs/uavsim.schema.json
# A 1 km goto across the large site at 30 m, round the buildings and masts that stand on
# the straight line: A* at the default 1 m over a grid of 1e8 cells.
scenario:
  name: large_site_goto
  world: ../worlds/large_site.yaml
  mission: {type: goto, start: [10, 10, 30], goal: [810, 610, 30]}
  planner: {type: astar, safety_radius: 2.0}
  trajectory: {max_speed: 5.0, max_accel: 2.0}
  sim: {max_time: 300, seed: 1}
  success: {goal_tolerance: 0.5, min_clearance: 0.5}
