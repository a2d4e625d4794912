# inspect_tower round the yard's smaller, yawed lattice at a standoff of 4 m with the default
# camera (tests/sim/flight/inspect_tower_test.cc).
scenario:
  name: lattice_yard_inspection
  world: lattice_yard.yaml
  vehicle: {payload: {camera: {}}}
  mission: {type: inspect_tower, start: [18, 20, 3], tower: mast, standoff: 4.0}
  planner: {type: astar, resolution: 0.5, safety_radius: 1.0}
  trajectory: {max_speed: 2.0, max_accel: 1.5}
  sim: {max_time: 900, seed: 1}
  success: {goal_tolerance: 0.5, min_clearance: 0.5}
