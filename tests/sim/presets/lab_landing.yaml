# From the far corner of the lab onto the 0.5 m pad, approached 1 m above it.
scenario:
  name: lab_landing
  world: lab.yaml
  mission: {type: land, start: [1.5, 8.5, 2.0], pad: pad, approach_height: 1.0}
  planner: {type: astar, resolution: 0.25, safety_radius: 0.2}
  trajectory: {max_speed: 1.0, max_accel: 1.0}
  sim: {max_time: 40, seed: 1}
