# Across the lab and around its pillar at walking pace, in a draught; every vehicle preset
# flies it with its default gains (tests/sim/vehicle_presets_flight_test.cc).
scenario:
  name: lab_goto
  world: lab.yaml
  mission: {type: goto, start: [1.5, 1.5, 1.5], goal: [8.5, 8.5, 1.5]}
  planner: {type: astar, resolution: 0.25, safety_radius: 0.2}
  trajectory: {max_speed: 1.5, max_accel: 1.0}
  disturbances:
    wind: {mean: [0.5, 0.2, 0.0]}
  sim: {max_time: 40, seed: 1}
  success: {goal_tolerance: 0.05, min_clearance: 0.15}
