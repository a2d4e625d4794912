# yaml-language-server: $schema=../docs/uavsim.schema.json
# Task uavsim/Avoid-v0 of the gymnasium environments (uavsim.gym, docs/python.md): fly 80 m
# across the open field through 25 trees planted anew every episode, which the planner does
# not know (its straight reference runs through them) and a 32-beam horizontal lidar sees out
# to 15 m; its ranges are in the observation.
scenario:
  name: gym_avoid
  world: ../worlds/open_field.yaml
  mission: {type: goto, start: [10, 50, 3], goal: [90, 50, 3]}
  planner: {type: straight, resolution: 2.0}
  trajectory: {max_speed: 5.0, max_accel: 2.0}
  controller: {reactive: false}  # the agent, not the reactive layer, avoids the trees
  disturbances:
    sensors:
      range: {type: lidar, horizontal_beams: 32, vertical_beams: 1, rate_hz: 20, max_range: 15}
  sim: {max_time: 60}
  success: {goal_tolerance: 1.0, min_clearance: 0.3, settle_time: 0.5}
  monte_carlo:
    runs: 100
    seed: 37
    variations:
      - {path: mission.start.1, uniform: [35, 65]}
      - {path: mission.goal.1, uniform: [35, 65]}
    obstacles:
      count: 25
      class: tree
      known: false
      cylinder: {radius: 0.5, height: 12}
      region: {min: [20, 25, 6], max: [80, 75, 6]}
      min_spacing: 5
      keep_clear: 4
