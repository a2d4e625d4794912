# yaml-language-server: $schema=../docs/uavsim.schema.json
# The landing study's experiment (landing_apf_aco.txt, Table 3): three landing trials among
# static obstacles around the pad (the U of walls and the canopy of worlds/landing_site.yaml),
# each from its own start 11 to 15 m from the pad, west of the U's opening (the study's
# trajectories are 11.8 to 14.7 m long); planned by the potential-field ant colony, smoothed
# by the cubic B-spline, tracked by the default cascade (with its final-descent schedule, no
# per-scenario gains), on motion-capture-grade sensing fused with the IMU (the
# study's practical setup: "VIO or motion capture"). The study gives no wind; chosen: light
# air (1 m/s, light turbulence) as scenarios/landing_apf_aco.yaml.
# tools/reproduce_papers.sh flies the 3 runs and writes docs/paper_results.md.
scenario:
  name: paper_landing_apf_aco
  world: ../worlds/landing_site.yaml
  mission: {type: land, start: [9, 20, 4], pad: pad_a, approach_height: 3.0, descent_speed: 0.25}
  planner: {type: apf_aco, resolution: 0.5, safety_radius: 0.5}
  trajectory: {max_speed: 2.0, max_accel: 1.5}
  controller: {estimator: ekf}  # the default gains; the EKF fuses the 5 mm fixes
  disturbances:
    wind: {mean: [1.0, 0.5, 0], reference_height: 10, turbulence: light}
    sensors:
      gps: {sigma: 0.005, rate_hz: 100}  # motion capture
      imu: {rate_hz: 500, gyro_noise: 0.003, accel_noise: 0.05, gyro_bias_walk: 0.0001,
            accel_bias_walk: 0.001}
  sim: {max_time: 120, seed: 1}
  success: {min_clearance: 0.3, max_touchdown_speed: 0.5}
  monte_carlo:
    runs: 3
    seed: 3
    variations:
      - {path: mission.start.0, uniform: [7, 10]}
      - {path: mission.start.1, uniform: [14, 26]}
