# yaml-language-server: $schema=../docs/uavsim.schema.json
# The inspection study's task: fly to the line corridor's three-phase line and along it,
# 5 m beside the outer phase and 2 m above it, from tower to tower, planned by A*. The pass
# starts and ends where it is clear of the towers by the safety radius.
scenario:
  name: line_inspection
  world: ../worlds/line_corridor.yaml
  mission: {type: inspect_line, start: [10, 20, 27], line: line_a, standoff: 5.0, height_offset: 2.0}
  planner: {type: astar, resolution: 1.0, safety_radius: 1.5}
  trajectory: {max_speed: 2.0, max_accel: 1.5}
  disturbances:
    wind: {mean: [0, 1.5, 0], turbulence: light}
  sim: {max_time: 150, seed: 1}
  success: {goal_tolerance: 0.5, min_clearance: 0.5}
