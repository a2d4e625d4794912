# yaml-language-server: $schema=../docs/uavsim.schema.json
# Monte Carlo re-planning in a yard: from (8, 25, 6) to (92, 25, 6) past fixed objects of
# several shapes the planner does not know of (worlds/replan_yard.yaml: containers lower than
# the flight is high plus the inflation, a crane mast, lamp posts, a fence) and 6 unknown
# boxes planted anew in every run in a band around the straight line, in a wind drawn per run.
# A 64 x 16 beam lidar maps them in flight. docs/replanning.md gives the figures of
# `uavsim batch scenarios/batch_replan_yard.yaml --runs 200`.
scenario:
  name: batch_replan_yard
  world: ../worlds/replan_yard.yaml
  mission: {type: goto, start: [8, 25, 6], goal: [92, 25, 6]}
  planner: {type: astar, resolution: 1.0, safety_radius: 1.0}
  trajectory: {max_speed: 3.0, max_accel: 2.0}
  controller: {reactive: false}
  disturbances:
    wind: {mean: [0, 0, 0]}
    sensors:
      range: {type: lidar, horizontal_beams: 64, vertical_beams: 16, rate_hz: 10,
              max_range: 30}
  replanning: {enabled: true, rate_hz: 5, horizon_s: 4}
  sim: {max_time: 150}
  success: {goal_tolerance: 0.5, min_clearance: 0.5}
  monte_carlo:
    runs: 200
    seed: 38
    variations:
      - {path: disturbances.wind.mean.0, uniform: [-2, 2]}
      - {path: disturbances.wind.mean.1, uniform: [-2, 2]}
    obstacles:
      count: 6
      class: building
      known: false
      box: {size: [2, 3, 7]}
      region: {min: [18, 19, 3.5], max: [86, 31, 3.5]}
      yaw_deg: [0, 180]
      min_spacing: 7
      keep_clear: 5
