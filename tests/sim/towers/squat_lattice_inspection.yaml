# inspect_tower round a squat, broad lattice of the tests' own with the default camera at a
# standoff of 4 m (tests/sim/flight/inspect_tower_test.cc).
scenario:
  name: squat_lattice_inspection
  world: squat_lattice.yaml
  vehicle: {payload: {camera: {}}}
  mission: {type: inspect_tower, start: [15, 30, 3], tower: pylon, standoff: 4.0}
  planner: {type: astar, resolution: 0.5, safety_radius: 1.0}
  trajectory: {max_speed: 2.0, max_accel: 1.5}
  sim: {max_time: 900, seed: 1}
  success: {goal_tolerance: 0.5, min_clearance: 0.5}
