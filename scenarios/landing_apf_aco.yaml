# yaml-language-server: $schema=../docs/uavsim.schema.json
# The landing study's mission: from outside the landing site, into the U of walls and
# down onto pad_a, planned by the potential-field ant colony. Mocap-grade sensing (5 mm
# at 100 Hz, fused with the IMU by the EKF) and light wind with light turbulence.
scenario:
  name: landing_apf_aco
  world: ../worlds/landing_site.yaml
  mission: {type: land, start: [36, 20, 5], pad: pad_a, approach_height: 3.0, descent_speed: 0.25}
  planner: {type: apf_aco, resolution: 0.5, safety_radius: 0.5}
  trajectory: {max_speed: 2.0, max_accel: 1.5}
  # The default controller's gains (its drag model, disturbance observer and final-descent
  # schedule need no per-scenario tuning, docs/control.md); the EKF fuses the 5 mm fixes.
  controller: {estimator: ekf}
  disturbances:
    wind: {mean: [1.0, 0.5, 0], reference_height: 10, turbulence: light}
    sensors:
      gps: {sigma: 0.005, rate_hz: 100}  # motion capture
      imu: {rate_hz: 500, gyro_noise: 0.003, accel_noise: 0.05, gyro_bias_walk: 0.0001,
            accel_bias_walk: 0.001}
  sim: {max_time: 120, seed: 1}
  success: {min_clearance: 0.3, max_touchdown_speed: 0.5}
