# yaml-language-server: $schema=../docs/uavsim.schema.json
# Monte Carlo re-planning: across the open field from (10, 50, 8) to (90, 50, 8) through 14
# trees the planner does not know of (`known: false`), planted anew in every run in a band
# around the straight line, in a wind drawn per run. A 64 x 16 beam lidar maps them in flight.
# `uavsim batch scenarios/batch_replan.yaml --runs 200` with re-planning on, and with
# `--set replanning.enabled=false`, gives the figures in docs/replanning.md.
scenario:
  name: batch_replan
  world: ../worlds/open_field.yaml
  mission: {type: goto, start: [10, 50, 8], goal: [90, 50, 8]}
  planner: {type: astar, resolution: 1.0, safety_radius: 1.0}
  trajectory: {max_speed: 3.0, max_accel: 2.0}
  controller: {reactive: false}  # the re-planner alone, not the reactive layer, avoids the trees
  disturbances:
    wind: {mean: [0, 0, 0]}
    sensors:
      range: {type: lidar, horizontal_beams: 64, vertical_beams: 16, rate_hz: 10,
              max_range: 30}
  replanning: {enabled: true, rate_hz: 5, horizon_s: 4}
  sim: {max_time: 120}
  success: {goal_tolerance: 0.5, min_clearance: 0.5}
  monte_carlo:
    runs: 200
    seed: 2027
    variations:
      - {path: disturbances.wind.mean.0, uniform: [-2, 2]}
      - {path: disturbances.wind.mean.1, uniform: [-2, 2]}
    obstacles:
      count: 14
      class: tree
      known: false
      cylinder: {radius: 0.5, height: 16}
      region: {min: [20, 44, 8], max: [80, 56, 8]}
      min_spacing: 5
      keep_clear: 5
