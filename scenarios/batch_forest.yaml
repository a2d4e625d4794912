# yaml-language-server: $schema=../docs/uavsim.schema.json
# The Monte Carlo benchmark: across the 100 m open field from (10, 10, 10) to
# (90, 90, 10) through a forest of 30 trees planted anew in every run, in a wind
# whose mean, like the vehicle's mass, is drawn per run. `uavsim batch
# scenarios/batch_forest.yaml` flies 1000 runs (docs/batch.md has the figures).
scenario:
  name: batch_forest
  world: ../worlds/open_field.yaml
  mission: {type: goto, start: [10, 10, 10], goal: [90, 90, 10]}
  planner: {type: astar, resolution: 2.0, safety_radius: 1.0}
  trajectory: {max_speed: 4.0, max_accel: 2.0}
  disturbances:
    wind: {mean: [0, 0, 0]}
  sim: {max_time: 90}
  success: {goal_tolerance: 0.5, min_clearance: 0.5}
  monte_carlo:
    runs: 1000
    seed: 2026
    variations:
      - {path: disturbances.wind.mean.0, uniform: [-3, 3]}
      - {path: disturbances.wind.mean.1, normal: [0, 1], truncate: [-2, 2]}
      - {path: vehicle.mass, normal: [2.5, 0.1], truncate: [2.2, 2.8]}
    obstacles:
      count: 30
      class: tree
      cylinder: {radius: 0.4, height: 14}
      region: {min: [0, 0, 7], max: [100, 100, 7]}
      min_spacing: 6
      keep_clear: 5
