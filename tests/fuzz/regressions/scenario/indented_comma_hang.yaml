# The Monte Carlo benchmark: across the 100 m open field from (10, 10, 10) to
# (90, 90, 10) through a forest of 30 trees p mass, is drawn per run. `uavsim batch
# scenarios/batch_forest.yaml`carlo:
    runs: 1000
    seed: 2026
    variations:
      - {path: disturbances.wind.mean.0, uniform: [-3, 3]}
      - {path: disturbances.wind.mean.1, normal: [0, 1], truncate: [-1, 2]}
      - {path: vehicle.mass, normal: [2.5, 0.1], truncate: [2.2, 2.8]}
    obstacles:
      count: 30
      class: tree
      cylinder: {radius: 0.4, height: 14}
      region: {min: [0, 0, 7], max: [137, 100, 7]}
   , height: 14}
      region: {min: [0, 0, 7], max: [137, 100, 7]}
      min_spacing: 6
      keep_clear: 5
