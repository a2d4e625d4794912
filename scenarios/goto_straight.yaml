# yaml-language-server: $schema=../docs/uavsim.schema.json
# The walking skeleton's mission: fly a straight reference from (10, 10, 10) to
# (40, 30, 15) with a smooth speed profile, then hold at the goal.
scenario:
  name: goto_straight
  world: ../worlds/open_field.yaml
  vehicle: {preset: f450}
  mission:
    type: goto
    start: [10, 10, 10]
    goal: [40, 30, 15]
  planner: {type: straight}
  trajectory: {max_speed: 3.0, max_accel: 2.0}
  disturbances:
    wind: {mean: [1.0, 0.5, 0], gusts: [{start: 8, duration: 2, amplitude: [3, 0, 0]}]}
  sim: {physics_hz: 1000, control_hz: 500, max_time: 60, seed: 1}
  success: {goal_tolerance: 0.3, min_clearance: 0.5}
