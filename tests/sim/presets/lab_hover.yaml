# Holding a point in a draught of 0.5 m/s with a gust of 1 m/s: settles within 2 cm.
scenario:
  name: lab_hover
  world: lab.yaml
  mission: {type: goto, start: [2.5, 5.0, 1.5], goal: [2.5, 5.0, 1.5]}
  planner: {type: straight}
  disturbances:
    wind: {mean: [0.5, 0.0, 0.0], gusts: [{start: 3, duration: 1, amplitude: [1.0, 0.5, 0]}]}
  sim: {max_time: 15, seed: 1}
  success: {goal_tolerance: 0.02, settle_time: 8}
