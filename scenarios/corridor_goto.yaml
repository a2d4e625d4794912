# yaml-language-server: $schema=../docs/uavsim.schema.json
# Across a line corridor at conductor height: from the south-west to the north-east,
# through the span between the towers, where the three phases sag below and the
# earth wires run above.
scenario:
  name: corridor_goto
  world: ../worlds/line_corridor.yaml
  mission: {type: goto, start: [10, 20, 27], goal: [90, 80, 27]}
  planner: {type: astar, resolution: 1.0, safety_radius: 1.5}
  trajectory: {max_speed: 3.0, max_accel: 2.0}
  disturbances:
    wind: {mean: [0, 1.5, 0]}
  sim: {max_time: 120, seed: 1}
  success: {goal_tolerance: 0.5, min_clearance: 0.5}
